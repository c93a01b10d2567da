// Blow-up detection: a fluid that left its sane range is reported with where
// and when, instead of being written out as NaN frames.
#pragma once

#include <stdexcept>
#include <string>

#include "engine/lbm/fluid_solver.hpp"

namespace pf::lbm {

struct SaneRange {
  double min_density = 0.5;
  double max_density = 2.0;
  // |u| = 0.4 c is Mach 0.69 on D2Q9 (c_s = 1/sqrt 3): far past where the
  // low-Mach expansion of f_eq holds.
  double max_speed = 0.4;
};

class NumericalBlowup : public std::runtime_error {
 public:
  NumericalBlowup(const std::string& message, long step, int x, int y)
      : std::runtime_error(message), step_(step), x_(x), y_(y) {}
  long step() const { return step_; }
  int x() const { return x_; }
  int y() const { return y_; }

 private:
  long step_;
  int x_;
  int y_;
};

// True when the totals of some of the kernel's rows show no sign of trouble that part of the
// lattice can show (finite sums, speeds in range): rows that fail it make the whole lattice's
// totals fail totals_are_sane().
bool partial_totals_are_sane(const FluidStepTotals& part, const SaneRange& range);

// True when the kernel's totals show no sign of trouble (cheap, every step).
bool totals_are_sane(const FluidStepTotals& totals, double cells, const SaneRange& range);

// Finds the first cell of `solver` outside `range`; returns false if none.
bool find_insane_cell(const FluidSolver& solver, const SaneRange& range, int& x, int& y,
                      double& rho, double& speed);

}  // namespace pf::lbm
