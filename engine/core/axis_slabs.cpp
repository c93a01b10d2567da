// Axis slabs (see axis_slabs.hpp).
#include "engine/core/axis_slabs.hpp"

#include <algorithm>
#include <stdexcept>

namespace pf {

AxisSlab axis_slab(int global_planes, int rank, int ranks) {
  if (ranks < 1 || rank < 0 || rank >= ranks)
    throw std::invalid_argument("axis_slab: rank outside 0..ranks-1");
  if (global_planes < ranks)
    throw std::invalid_argument("the pipe has fewer planes along its axis than there are ranks");
  const int base = global_planes / ranks, extra = global_planes % ranks;
  return {rank * base + std::min(rank, extra), base + (rank < extra ? 1 : 0), global_planes};
}

void SingleRankCommunicator::exchange_with_neighbours(std::span<const double> to_previous,
                                                      std::span<const double> to_next,
                                                      std::span<double> from_previous,
                                                      std::span<double> from_next) {
  std::copy(to_next.begin(), to_next.end(), from_previous.begin());
  std::copy(to_previous.begin(), to_previous.end(), from_next.begin());
}

void SingleRankCommunicator::all_gather(std::span<const double> mine, std::span<const int>,
                                        std::span<double> all) {
  std::copy(mine.begin(), mine.end(), all.begin());
}

void SingleRankCommunicator::gather_to_first(std::span<const double> mine, std::span<const int>,
                                             std::span<double> all) {
  std::copy(mine.begin(), mine.end(), all.begin());
}

SlabCommunicator& single_rank() {
  static SingleRankCommunicator comm;
  return comm;
}

std::vector<int> slab_counts(const SlabCommunicator& comm, int global_planes, int width) {
  std::vector<int> counts(comm.ranks());
  for (int r = 0; r < comm.ranks(); ++r)
    counts[r] = axis_slab(global_planes, r, comm.ranks()).planes * width;
  return counts;
}

std::vector<double> axis_totals(SlabCommunicator& comm, const AxisSlab& slab,
                                std::span<const double> local, int width,
                                std::span<const bool> maximum) {
  if (local.size() != std::size_t(slab.planes) * width || maximum.size() != std::size_t(width))
    throw std::invalid_argument("axis_totals: size mismatch");
  const std::vector<int> counts = slab_counts(comm, slab.global_planes, width);
  std::vector<double> planes(std::size_t(slab.global_planes) * width);
  comm.all_gather(local, counts, planes);
  std::vector<double> totals(width, 0.0);
  for (int x = 0; x < slab.global_planes; ++x)
    for (int c = 0; c < width; ++c) {
      const double v = planes[std::size_t(x) * width + c];
      totals[c] = maximum[c] ? std::max(totals[c], v) : totals[c] + v;
    }
  return totals;
}

void gather_rows_to_first(SlabCommunicator& comm, const AxisSlab& slab, std::size_t rows,
                          std::span<const double> local, std::vector<double>& whole) {
  if (local.size() != rows * slab.planes)
    throw std::invalid_argument("gather_rows_to_first: size mismatch");
  const std::vector<int> counts = slab_counts(comm, slab.global_planes, static_cast<int>(rows));
  const std::size_t total = rows * slab.global_planes;
  if (comm.ranks() == 1) {
    whole.assign(local.begin(), local.end());
    return;
  }
  std::vector<double> by_rank(comm.is_first() ? total : 0);
  comm.gather_to_first(local, counts, by_rank);
  whole.clear();
  if (!comm.is_first()) return;
  whole.resize(total);
  std::size_t offset = 0;
  for (int r = 0; r < comm.ranks(); ++r) {
    const AxisSlab s = axis_slab(slab.global_planes, r, comm.ranks());
    for (std::size_t row = 0; row < rows; ++row)
      std::copy_n(by_rank.begin() + offset + row * s.planes, s.planes,
                  whole.begin() + row * slab.global_planes + s.first);
    offset += rows * s.planes;
  }
}

}  // namespace pf
