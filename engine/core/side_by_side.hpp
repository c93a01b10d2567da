// Two independent tasks of one time step, run on two threads of an OpenMP
// team at once, or one after the other. A step's serial tail (the wall model
// beside the particles' chain of DEM and mapping) otherwise leaves the second
// core idle while the first works.
#pragma once

#include <omp.h>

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
  if (!concurrent) {
    guarded(0, first);
    guarded(1, second);
  } else {
    // One task per thread of a team of two, by thread number: an OpenMP `sections` construct may
    // hand both sections to whichever thread arrives first. A team that got one thread runs both.
#pragma omp parallel num_threads(2)
    {
      const int thread = omp_get_thread_num();
      const bool alone = omp_get_num_threads() < 2;
      if (thread == 0) guarded(0, first);
      if (thread == 1 || alone) guarded(1, second);
    }
  }
  for (const std::exception_ptr& e : failure)
    if (e) std::rethrow_exception(e);
}

}  // namespace pf
