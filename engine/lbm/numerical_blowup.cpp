// Blow-up detection (see numerical_blowup.hpp).
#include "engine/lbm/numerical_blowup.hpp"

#include <cmath>


namespace pf::lbm {

bool partial_totals_are_sane(const FluidStepTotals& part, const SaneRange& range) {
  return std::isfinite(part.mass) && part.max_speed2 < range.max_speed * range.max_speed &&
         std::isfinite(part.momentum_x) && std::isfinite(part.momentum_y);
}

bool totals_are_sane(const FluidStepTotals& totals, double cells, const SaneRange& range) {
  const double mean_density = totals.mass / cells;
  // NaN anywhere makes the sums NaN and these comparisons false.
  return mean_density > range.min_density && mean_density < range.max_density &&
         partial_totals_are_sane(totals, range);
}

bool find_insane_cell(const FluidSolver& solver, const SaneRange& range, int& x, int& y,
                      double& rho, double& speed) {
  for (int j = 0; j < solver.ny(); ++j) {
    for (int i = 0; i < solver.nx(); ++i) {
      double f[kQ];
      solver.streamed_populations(i, j, f);
      const CellMoments m =
          cell_moments(f, solver.body_acceleration_x(), solver.body_acceleration_y());
      const double s = std::sqrt(m.ux * m.ux + m.uy * m.uy);
      if (!(m.rho > range.min_density && m.rho < range.max_density && s < range.max_speed)) {
        x = i;
        y = j;
        rho = m.rho;
        speed = s;
        return true;
      }
    }
  }
  return false;
}

}  // namespace pf::lbm
