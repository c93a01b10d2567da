// The slab communicator over MPI (see mpi_slab_communicator.hpp).
#include "app/mpi_slab_communicator.hpp"

#include <mpi.h>

#include <vector>

namespace pf::app {

namespace {

std::vector<int> displacements(std::span<const int> counts) {
  std::vector<int> displs(counts.size(), 0);
  for (std::size_t r = 1; r < counts.size(); ++r) displs[r] = displs[r - 1] + counts[r - 1];
  return displs;
}

}  // namespace

MpiSlabCommunicator::MpiSlabCommunicator() {
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks_);
}

void MpiSlabCommunicator::exchange_with_neighbours(std::span<const double> to_previous,
                                                   std::span<const double> to_next,
                                                   std::span<double> from_previous,
                                                   std::span<double> from_next) {
  const int previous = (rank_ + ranks_ - 1) % ranks_, next = (rank_ + 1) % ranks_;
  constexpr int kUpward = 1, kDownward = 2;
  MPI_Sendrecv(to_next.data(), static_cast<int>(to_next.size()), MPI_DOUBLE, next, kUpward,
               from_previous.data(), static_cast<int>(from_previous.size()), MPI_DOUBLE, previous,
               kUpward, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  MPI_Sendrecv(to_previous.data(), static_cast<int>(to_previous.size()), MPI_DOUBLE, previous,
               kDownward, from_next.data(), static_cast<int>(from_next.size()), MPI_DOUBLE, next,
               kDownward, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
}

void MpiSlabCommunicator::all_gather(std::span<const double> mine, std::span<const int> counts,
                                     std::span<double> all) {
  const std::vector<int> displs = displacements(counts);
  MPI_Allgatherv(mine.data(), static_cast<int>(mine.size()), MPI_DOUBLE, all.data(), counts.data(),
                 displs.data(), MPI_DOUBLE, MPI_COMM_WORLD);
}

void MpiSlabCommunicator::gather_to_first(std::span<const double> mine, std::span<const int> counts,
                                          std::span<double> all) {
  const std::vector<int> displs = displacements(counts);
  MPI_Gatherv(mine.data(), static_cast<int>(mine.size()), MPI_DOUBLE, all.data(), counts.data(),
              displs.data(), MPI_DOUBLE, 0, MPI_COMM_WORLD);
}

int MpiSlabCommunicator::max_over_ranks(int value) {
  int result = value;
  MPI_Allreduce(&value, &result, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  return result;
}

}  // namespace pf::app
