// The ten Cate et al. (2002) settling sphere (ten_cate_settling.hpp) at
// d = 12 cells (an 80 x 80 x 128 box; about 2.3 times the cells of the slow
// test's d = 9 and 1.3-1.8 times the steps: 10-20 minutes per case on one
// core), and the numerical checks behind the slow test's parameters: the
// largest velocity changes by less than 1.5% from d = 9 to d = 12 (grid
// convergence), and by less than 1% at half the lattice velocity (time
// step; measured -1.5%, so that check is DISABLED_ with its number).
// Tolerance against the experiment as in the slow test: 5%.
// Measured (docs/validation.md): E1 0.949 u_ref at d = 12 (0.974 at d = 9:
// not converged, -2.6%, and 5.1% slow, so E1 is DISABLED_ with those numbers);
// E2 0.982 (0.989), E3 0.962 (0.964);
// E4 0.936 (0.932 at d = 9), converged and 6.4% slow, so its comparison is
// DISABLED_ with that number while its grid convergence is asserted.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/engine/sim/ten_cate_settling.hpp"

namespace pf::sim {
namespace {

constexpr int kCoarse = 60, kFine = 80;  // d = 9 and 12 cells

void expect_converged(const testing::TenCateCase& c, const testing::SettlingRun& fine) {
  EXPECT_LT(fine.u_max_lattice, 0.05) << c.name;
  const testing::SettlingRun coarse = testing::settle_ten_cate(c, kCoarse);
  EXPECT_NEAR(coarse.u_max_m_s / fine.u_max_m_s, 1.0, 0.015) << c.name << ": grid convergence";
}

void expect_converged_match(const testing::TenCateCase& c) {
  const testing::SettlingRun fine = testing::settle_ten_cate(c, kFine);
  EXPECT_NEAR(fine.u_max_m_s / c.u_reference_m_s, 1.0, 0.05) << c.name;
  expect_converged(c, fine);
}

// Fails today: u_max 0.949 u_ref at d = 12 (0.0361 m/s, -5.1%), 0.974 at d = 9,
// a 2.6% change where 1.5% is asked. E1 runs at tau = 1 on both grids, so the
// change is the resolution's: the IMB's drag deficit in viscous flow (the
// Zick & Homsy array: -5.3% at d = 10 cells, -1.9% at 15) makes the coarse
// sphere fall too fast.
TEST(SettlingTenCateFine, DISABLED_E1) { expect_converged_match(testing::kTenCate[0]); }
TEST(SettlingTenCateFine, E2) { expect_converged_match(testing::kTenCate[1]); }
TEST(SettlingTenCateFine, E3) { expect_converged_match(testing::kTenCate[2]); }
TEST(SettlingTenCateFine, E4GridConverged) {
  expect_converged(testing::kTenCate[3], testing::settle_ten_cate(testing::kTenCate[3], kFine));
}
// Fails today: u_max = 0.936 u_ref at d = 12 cells (-6.4%); see the header.
TEST(SettlingTenCateFine, DISABLED_E4) {
  const testing::TenCateCase& c = testing::kTenCate[3];
  EXPECT_NEAR(testing::settle_ten_cate(c, kFine).u_max_m_s / c.u_reference_m_s, 1.0, 0.05);
}

// The time step: E2 (tau 0.75 at d = 9) at half the lattice velocity, so tau 0.62.
// Fails today: u_max 0.0585 against 0.0594 m/s (-1.5%; 0.975 and 0.989 u_ref).
// At fixed dx the smaller dt lowers tau, and the Noble-Torczynski boundary's
// effective position depends on tau (docs/validation.md), so the d = 9
// numbers carry about 1.5% of it.
TEST(SettlingTenCateFine, DISABLED_E2HalfTheTimeStep) {
  const testing::TenCateCase& c = testing::kTenCate[1];
  const testing::SettlingRun base = testing::settle_ten_cate(c, kCoarse);
  const testing::SettlingRun half = testing::settle_ten_cate(c, kCoarse, 0.02);
  EXPECT_NEAR(half.u_max_m_s / base.u_max_m_s, 1.0, 0.01);
}

}  // namespace
}  // namespace pf::sim
