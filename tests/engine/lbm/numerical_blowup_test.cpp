// The blow-up guard finds the cell that left its sane range.
#include "engine/lbm/numerical_blowup.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace pf::lbm {
namespace {

TEST(NumericalBlowup, FindsTheCellWithNaN) {
  FluidSolver solver(20, 10, CollisionParameters{});
  const std::size_t n = 200;
  std::vector<double> rho(n, 1.0), zero(n, 0.0);
  solver.initialize_equilibrium(rho, zero, zero);
  std::vector<double> populations = solver.post_collision_populations();
  populations[3 * n + 4 * 20 + 7] = std::numeric_limits<double>::quiet_NaN();  // direction 3 of (7, 4)
  solver.restore_post_collision_populations(std::move(populations));
  const FluidStepTotals t = solver.step();
  EXPECT_FALSE(totals_are_sane(t, n, SaneRange{}));
  int x = -1, y = -1;
  double r = 0, s = 0;
  ASSERT_TRUE(find_insane_cell(solver, SaneRange{}, x, y, r, s));
  // Direction 3 moves in -x: the NaN streamed from (7, 4) to (6, 4) and the
  // collision spread it over that cell's populations; the guard's own
  // streaming pass sees it in (6, 4) and its eight neighbours, and reports
  // the first of those in scan order, (5, 3).
  EXPECT_EQ(x, 5);
  EXPECT_EQ(y, 3);
}

TEST(NumericalBlowup, HealthyFlowIsSane) {
  FluidSolver solver(20, 10, CollisionParameters{});
  const std::size_t n = 200;
  std::vector<double> rho(n, 1.0), ux(n, 0.1), zero(n, 0.0);
  solver.initialize_equilibrium(rho, ux, zero);
  EXPECT_TRUE(totals_are_sane(solver.step(), n, SaneRange{}));
  int x, y;
  double r, s;
  EXPECT_FALSE(find_insane_cell(solver, SaneRange{}, x, y, r, s));
}

}  // namespace
}  // namespace pf::lbm
