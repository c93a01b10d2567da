// MPI session (see mpi_session.hpp).
#include "app/mpi_session.hpp"

#include <mpi.h>

#include <cstdlib>
#include <initializer_list>

namespace pf::app {

bool MpiSession::launched_by_mpirun() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE") || std::getenv("PMIX_RANK");
}

namespace {
int integer_variable(std::initializer_list<const char*> names, int fallback) {
  for (const char* name : names)
    if (const char* value = std::getenv(name)) return std::atoi(value);
  return fallback;
}
}  // namespace

int MpiSession::environment_size() {
  return integer_variable({"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"}, 1);
}

int MpiSession::environment_rank() {
  return integer_variable({"OMPI_COMM_WORLD_RANK", "PMI_RANK", "PMIX_RANK"}, 0);
}

bool MpiSession::initialized() {
  int flag = 0;
  MPI_Initialized(&flag);
  return flag != 0;
}

MpiSession::MpiSession() {
  if (!launched_by_mpirun()) return;
  MPI_Init(nullptr, nullptr);
  active_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() {
  if (active_) MPI_Finalize();
}

void MpiSession::barrier() const {
  if (active_) MPI_Barrier(MPI_COMM_WORLD);
}

int MpiSession::max_over_ranks(int value) const {
  if (!active_) return value;
  int result = value;
  MPI_Allreduce(&value, &result, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  return result;
}

}  // namespace pf::app
