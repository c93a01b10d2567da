// MpiSession: MPI for the life of a command when it was started by mpirun,
// nothing otherwise (a plain `pipeflow sweep` needs no MPI runtime).
#pragma once

namespace pf::app {

class MpiSession {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  void barrier() const;
  // The worst exit code over all ranks (every rank gets it).
  int max_over_ranks(int value) const;

  static bool launched_by_mpirun();
  // The job's size and this process's rank as mpirun's environment gives them, without
  // initialising MPI (1 and 0 outside mpirun).
  static int environment_size();
  static int environment_rank();
  // MPI is already initialised in this process (by an enclosing session).
  static bool initialized();

 private:
  bool active_ = false;
  int rank_ = 0;
  int size_ = 1;
};

}  // namespace pf::app
