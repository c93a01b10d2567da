// Two independent tasks of one time step, run on two threads of an OpenMP
// team at once, or one after the other. A step's serial tail (the wall model
// beside the particles' chain of DEM and mapping) otherwise leaves the second
// core idle while the first works.
#pragma once

#include <exception>

namespace pf {

// Runs first() and second(), concurrently when `concurrent` (the caller
// checks that they share no mutable state), in that order otherwise. An
// exception from either is rethrown once both have finished, the first
// task's before the second's, so a failure reads the same either way.
template <class First, class Second>
void run_side_by_side(bool concurrent, First&& first, Second&& second) {
  std::exception_ptr failure[2];
  const auto guarded = [&failure](int k, auto& task) {
    try {
      task();
    } catch (...) {
      failure[k] = std::current_exception();
    }
  };
#pragma omp parallel sections num_threads(2) if (concurrent)
  {
#pragma omp section
    guarded(0, first);
#pragma omp section
    guarded(1, second);
  }
  for (const std::exception_ptr& e : failure)
    if (e) std::rethrow_exception(e);
}

}  // namespace pf
