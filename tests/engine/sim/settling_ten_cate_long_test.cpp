// The ten Cate et al. (2002) settling sphere (ten_cate_settling.hpp) at
// d = 12 cells (an 80 x 80 x 128 box; about 2.3 times the cells of the slow
// test's d = 9 and more steps: some 10 minutes per case on one core), and the
// numerical checks behind the slow test's parameters: the largest velocity
// changes by less than 1.5% from d = 9 to d = 12 (grid convergence), and by
// less than 1% at half the lattice velocity (time step). Tolerance against
// the experiment as in the slow test: 5%.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/engine/sim/ten_cate_settling.hpp"

namespace pf::sim {
namespace {

void expect_converged_match(const testing::TenCateCase& c) {
  const testing::SettlingRun fine = testing::settle_ten_cate(c, 80);
  EXPECT_NEAR(fine.u_max_m_s / c.u_reference_m_s, 1.0, 0.05) << c.name;
  EXPECT_LT(fine.u_max_lattice, 0.05) << c.name;
  const testing::SettlingRun coarse = testing::settle_ten_cate(c, 60);
  EXPECT_NEAR(coarse.u_max_m_s / fine.u_max_m_s, 1.0, 0.015) << c.name << ": grid convergence";
}

TEST(SettlingTenCateFine, E1) { expect_converged_match(testing::kTenCate[0]); }
TEST(SettlingTenCateFine, E2) { expect_converged_match(testing::kTenCate[1]); }
TEST(SettlingTenCateFine, E3) { expect_converged_match(testing::kTenCate[2]); }
TEST(SettlingTenCateFine, E4) { expect_converged_match(testing::kTenCate[3]); }

// The time step: E2 (tau 0.75 at d = 9) at half the lattice velocity, so tau 0.62.
TEST(SettlingTenCateFine, E2HalfTheTimeStep) {
  const testing::TenCateCase& c = testing::kTenCate[1];
  const testing::SettlingRun base = testing::settle_ten_cate(c, 60);
  const testing::SettlingRun half = testing::settle_ten_cate(c, 60, 0.02);
  EXPECT_NEAR(half.u_max_m_s / base.u_max_m_s, 1.0, 0.01);
}

}  // namespace
}  // namespace pf::sim
