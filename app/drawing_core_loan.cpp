// A core lent to the drawing thread (see drawing_core_loan.hpp).
#include "app/drawing_core_loan.hpp"

#include <omp.h>
#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <vector>

namespace pf::app {

DrawingCoreLoan::DrawingCoreLoan() : threads_(omp_get_max_threads()) {}

void DrawingCoreLoan::before_step(bool drawing) {
  if (!possible()) return;
  const int threads = drawing ? threads_ - 1 : threads_;
  if (threads == step_threads_) return;
  omp_set_num_threads(threads);
  step_threads_ = threads;
}

void DrawingCoreLoan::end() {
  if (!possible()) return;
  omp_set_num_threads(threads_);
  step_threads_ = threads_;
}

void DrawingCoreLoan::take_the_lent_core() const {
  const int places = omp_get_num_places();
  if (places < 2) return;
  const int place = std::min(threads_, places) - 1;
  std::vector<int> processors(static_cast<std::size_t>(omp_get_place_num_procs(place)));
  if (processors.empty()) return;
  omp_get_place_proc_ids(place, processors.data());
  cpu_set_t set;
  CPU_ZERO(&set);
  for (const int processor : processors) CPU_SET(processor, &set);
  // Best effort: a refused binding leaves the drawing where the scheduler puts it.
  pthread_setaffinity_np(pthread_self(), sizeof set, &set);
}

}  // namespace pf::app
