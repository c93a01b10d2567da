// MpiSlabCommunicator: the 3D pipe's slab communicator (engine/core/axis_slabs.hpp)
// over MPI_COMM_WORLD, for a run started by mpirun (app/mpi_session.hpp).
#pragma once

#include "engine/core/axis_slabs.hpp"

namespace pf::app {

class MpiSlabCommunicator final : public SlabCommunicator {
 public:
  // MPI must be initialised (an active MpiSession) for the communicator's life.
  MpiSlabCommunicator();
  int rank() const override { return rank_; }
  int ranks() const override { return ranks_; }
  void exchange_with_neighbours(std::span<const double> to_previous, std::span<const double> to_next,
                                std::span<double> from_previous,
                                std::span<double> from_next) override;
  void all_gather(std::span<const double> mine, std::span<const int> counts,
                  std::span<double> all) override;
  void gather_to_first(std::span<const double> mine, std::span<const int> counts,
                       std::span<double> all) override;
  int max_over_ranks(int value) override;

 private:
  int rank_ = 0, ranks_ = 1;
};

}  // namespace pf::app
