// Domain decomposition of the 3D pipe along its axis (docs/method.md section 9):
// each rank owns a slab of consecutive x-planes, and the ranks form a periodic
// ring along x. The engine talks to the other ranks only through
// SlabCommunicator, so it builds and runs without MPI; the app supplies an MPI
// implementation (app/mpi_slab_communicator.hpp).
#pragma once

#include <span>
#include <vector>

namespace pf {

// The planes [first, first + planes) of global_planes.
struct AxisSlab {
  int first = 0;
  int planes = 0;
  int global_planes = 0;
};

// Rank `rank` of `ranks`: the planes split into blocks that differ by at most one.
AxisSlab axis_slab(int global_planes, int rank, int ranks);

class SlabCommunicator {
 public:
  virtual ~SlabCommunicator() = default;
  virtual int rank() const = 0;
  virtual int ranks() const = 0;
  // On the periodic ring: to_previous goes to rank - 1 and arrives there as its
  // from_next; to_next goes to rank + 1 and arrives as its from_previous. Every
  // rank passes buffers of the same sizes.
  virtual void exchange_with_neighbours(std::span<const double> to_previous,
                                        std::span<const double> to_next,
                                        std::span<double> from_previous,
                                        std::span<double> from_next) = 0;
  // Every rank's `mine` concatenated in rank order into `all` (of sum(counts)
  // values; counts[r] is rank r's size), on every rank.
  virtual void all_gather(std::span<const double> mine, std::span<const int> counts,
                          std::span<double> all) = 0;
  // The same, into `all` on rank 0 only (ignored elsewhere).
  virtual void gather_to_first(std::span<const double> mine, std::span<const int> counts,
                               std::span<double> all) = 0;
  virtual int max_over_ranks(int value) = 0;

  bool is_first() const { return rank() == 0; }
};

// One process owns the whole axis: its own neighbour on both sides.
class SingleRankCommunicator final : public SlabCommunicator {
 public:
  int rank() const override { return 0; }
  int ranks() const override { return 1; }
  void exchange_with_neighbours(std::span<const double> to_previous, std::span<const double> to_next,
                                std::span<double> from_previous,
                                std::span<double> from_next) override;
  void all_gather(std::span<const double> mine, std::span<const int> counts,
                  std::span<double> all) override;
  void gather_to_first(std::span<const double> mine, std::span<const int> counts,
                       std::span<double> all) override;
  int max_over_ranks(int value) override { return value; }
};

// A process-wide single-rank communicator, the default of the 3D solver.
SlabCommunicator& single_rank();

// counts[r] = width x the planes of rank r: the gather counts of per-plane data.
std::vector<int> slab_counts(const SlabCommunicator& comm, int global_planes, int width);

// Totals over the whole axis of per-plane values (this rank's planes x width,
// plane-major): summed plane by plane in global plane order, so that they are
// the same bits for any number of ranks; the columns marked in `maximum` take
// the largest value instead. Collective: every rank calls it.
std::vector<double> axis_totals(SlabCommunicator& comm, const AxisSlab& slab,
                                std::span<const double> local, int width,
                                std::span<const bool> maximum);

// A field of `rows` rows of this rank's planes (index row * slab.planes + x)
// gathered into the whole axis's field on rank 0 (index row * global_planes +
// global x); `whole` is left empty elsewhere. Collective.
void gather_rows_to_first(SlabCommunicator& comm, const AxisSlab& slab, std::size_t rows,
                          std::span<const double> local, std::vector<double>& whole);

}  // namespace pf
