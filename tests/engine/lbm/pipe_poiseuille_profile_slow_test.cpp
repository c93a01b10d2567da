// Hagen-Poiseuille flow in the round pipe (reference in pipe_poiseuille.hpp)
// at 32 cells across: relative L2 error of the profile below 1e-2 (issue 13's
// bound) with interpolated bounce-back, for both collision operators, under
// float64 and under float32 storage. Float32 keeps the float64 bound: its
// rounding (2^-24 of each stored f_i - w_i, ~1e-3 here) acts like a small
// steady force error over the viscous time, some 1e-6 of the profile, two
// orders below the discretisation error (3.8e-4, 5.7e-4); so the float32
// error must also stay within 1e-5 of the float64 one (measured: 9.7e-7
// regularized, 9.3e-7 BGK).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "tests/engine/lbm/pipe_poiseuille.hpp"

namespace pf::lbm {
namespace {

TEST(PipePoiseuille, RegularizedProfileAt32Cells) {
  const double err = testing::pipe_poiseuille(CollisionOperator::kRegularized, 0.8, 32).l2_error;
  std::printf("regularized tau=0.8 D=32: relative L2 error %.3e\n", err);
  EXPECT_LT(err, 1e-2);
}

TEST(PipePoiseuille, BgkProfileAt32Cells) {
  const double err = testing::pipe_poiseuille(CollisionOperator::kBgk, 0.8, 32).l2_error;
  std::printf("BGK tau=0.8 D=32: relative L2 error %.3e\n", err);
  EXPECT_LT(err, 1e-2);
}

void expect_float32_as_float64(CollisionOperator op) {
  const double e64 = testing::pipe_poiseuille(op, 0.8, 32).l2_error;
  const double e32 =
      testing::pipe_poiseuille(op, 0.8, 32, WallRule::kInterpolated, PopulationPrecision::kFloat32).l2_error;
  std::printf("%s tau=0.8 D=32: relative L2 error float32 %.6e, float64 %.6e\n",
              op == CollisionOperator::kBgk ? "BGK" : "regularized", e32, e64);
  EXPECT_LT(e32, 1e-2);
  EXPECT_LT(std::abs(e32 - e64), 1e-5);
}

TEST(PipePoiseuille, Float32StorageRegularizedProfileAt32Cells) {
  expect_float32_as_float64(CollisionOperator::kRegularized);
}

TEST(PipePoiseuille, Float32StorageBgkProfileAt32Cells) {
  expect_float32_as_float64(CollisionOperator::kBgk);
}

}  // namespace
}  // namespace pf::lbm
