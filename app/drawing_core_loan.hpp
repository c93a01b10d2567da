// DrawingCoreLoan: while a frame is drawn beside the time loop (background_film_recorder.hpp),
// the loop's steps run on one OpenMP thread fewer, so that the drawing has a core of its own
// instead of every thread of the step waiting at its barriers for a core that one of them shares
// with it (keeping them all gained nothing: bench/README.md, 2026-12-18). A run's results do not
// depend on its thread count, so they stay the same bit for bit.
#pragma once

namespace pf::app {

class DrawingCoreLoan {
 public:
  // The run's threads: OpenMP's count when the run starts.
  DrawingCoreLoan();
  // Whether there is a core to lend (two or more threads).
  bool possible() const { return threads_ > 1; }
  // Before each step: one thread fewer while `drawing`, all of them otherwise.
  void before_step(bool drawing);
  // Every thread back, after the loop.
  void end();
  // On the drawing thread, before it draws: with OpenMP's threads bound to places
  // (OMP_PROC_BIND), a new thread inherits the loop's first place and would share its core; it
  // takes the place of the loop's last thread, the one lent. Unbound, the scheduler places it.
  void take_the_lent_core() const;

 private:
  int threads_;
  int step_threads_ = 0;  // as last set for a step (0: not yet)
};

}  // namespace pf::app
