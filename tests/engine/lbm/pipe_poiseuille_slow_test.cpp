// Convergence of the round pipe's Hagen-Poiseuille profile (reference in
// pipe_poiseuille.hpp) from 16, 32 and 64 cells across. Interpolated
// bounce-back places the wall on the circle to second order (Bouzidi et al.
// 2001): the observed order log2(e16/e32), log2(e32/e64) must be about 2
// (here: above 1.6). The staircase (half-way bounce-back on the voxelised
// circle) is first order, and is checked to be so (below 1.5), which shows the
// test can tell the two apart.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "tests/engine/lbm/pipe_poiseuille.hpp"

namespace pf::lbm {
namespace {

void expect_order(CollisionOperator op, WallRule wall, double lowest, double highest) {
  double e[3];
  const double diameters[3] = {16, 32, 64};
  for (int i = 0; i < 3; ++i) e[i] = testing::pipe_poiseuille(op, 0.8, diameters[i], wall).l2_error;
  const double order_coarse = std::log2(e[0] / e[1]), order_fine = std::log2(e[1] / e[2]);
  std::printf("%s %s: L2 %.3e %.3e %.3e, order %.2f %.2f\n",
              op == CollisionOperator::kBgk ? "BGK" : "regularized",
              wall == WallRule::kInterpolated ? "interpolated" : "staircase", e[0], e[1], e[2],
              order_coarse, order_fine);
  const double mean_order = std::log2(e[0] / e[2]) / 2.0;
  EXPECT_GT(mean_order, lowest);
  EXPECT_LT(mean_order, highest);
}

TEST(PipePoiseuilleConvergence, InterpolatedWallIsSecondOrderRegularized) {
  expect_order(CollisionOperator::kRegularized, WallRule::kInterpolated, 1.6, 2.6);
}

TEST(PipePoiseuilleConvergence, InterpolatedWallIsSecondOrderBgk) {
  expect_order(CollisionOperator::kBgk, WallRule::kInterpolated, 1.6, 2.6);
}

TEST(PipePoiseuilleConvergence, StaircaseIsFirstOrder) {
  expect_order(CollisionOperator::kRegularized, WallRule::kStaircase, 0.0, 1.5);
}

}  // namespace
}  // namespace pf::lbm
