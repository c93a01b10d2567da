// Hagen-Poiseuille flow in the round pipe (reference in pipe_poiseuille.hpp)
// at 32 cells across: relative L2 error of the profile below 1e-2 (issue 13's
// bound) with interpolated bounce-back, for both collision operators.
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace pf::lbm
