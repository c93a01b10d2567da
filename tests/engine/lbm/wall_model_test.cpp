// The wall model's pieces against their closed forms (docs/method.md section 3).
#include "engine/lbm/wall_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace pf::lbm {
namespace {

// The tabulated inverse agrees with the bisection solve of Spalding's law to
// 1e-6 (relative) from the viscous sublayer to y+ = 1e7.
TEST(WallModel, TabulatedSpaldingInverseMatchesTheDirectSolve) {
  const WallModelParameters p;
  const SpaldingInverse inverse(p);
  double worst = 0;
  for (double log_re = -8; log_re < 16; log_re += 0.0137) {
    const double re = std::exp(log_re);
    const double exact = re / friction_velocity(re, 1.0, 1.0, p);
    worst = std::max(worst, std::abs(inverse.u_plus(re) / exact - 1.0));
  }
  EXPECT_LT(worst, 1e-6);
}

// Spalding's law has the viscous sublayer u+ = y+ and the log law
// u+ = ln(y+)/kappa + B as its limits (Spalding 1961).
TEST(WallModel, SpaldingLawHasTheSublayerAndLogLawLimits) {
  const WallModelParameters p;
  EXPECT_NEAR(spalding_y_plus(0.5, p), 0.5, 1e-4);
  const double u_plus = 30.0;
  const double y_plus = spalding_y_plus(u_plus, p);
  EXPECT_NEAR(std::log(y_plus) / p.karman + p.log_law_intercept, u_plus, 1e-3 * u_plus);
  // In the sublayer the friction velocity is sqrt(nu u / y).
  EXPECT_NEAR(friction_velocity(1e-4, 0.5, 1e-2, p), std::sqrt(1e-2 * 1e-4 / 0.5), 1e-6);
}

// Nikuradse's mixing length: l -> 0.4 y at the wall, 0.14 h on the axis.
TEST(WallModel, VanDriestDampingIsOneMinusTheExponentialBitForBit) {
  // Far from the wall the damping skips the exponential; it must still be 1 - exp(-y+/A+)
  // exactly, on both sides of where the shortcut starts (y+/A+ = 38).
  const WallModelParameters p;
  for (double x = 0.0; x < 60.0; x += 0.0625) {
    const double y_plus = x * p.van_driest_a_plus;
    ASSERT_EQ(van_driest_damping(y_plus, p), 1.0 - std::exp(-y_plus / p.van_driest_a_plus)) << y_plus;
  }
}

TEST(WallModel, NikuradseMixingLengthLimits) {
  const MixingLengthWallModel model(1000, 1e-5);
  EXPECT_NEAR(model.outer_mixing_length(0) / 0.5, 0.4, 1e-3);
  EXPECT_NEAR(model.outer_mixing_length(499) / 500.0, 0.14, 1e-6);
  EXPECT_DOUBLE_EQ(model.outer_mixing_length(0), model.outer_mixing_length(999));
}

// Without shear the eddy viscosity vanishes: every row relaxes at the
// molecular tau; a sheared row gets nu_t = l^2 |du/dy| on top.
TEST(WallModel, EddyViscosityFollowsTheMeanShear) {
  const double nu = 1e-5;
  MixingLengthWallModel model(20, nu);
  model.update(std::vector<double>(20, 0.01));
  for (double tau : model.row_relaxation()) EXPECT_DOUBLE_EQ(tau, 3 * nu + 0.5);
  std::vector<double> u(20);
  for (int j = 0; j < 20; ++j) u[j] = 1e-3 * std::min(j + 0.5, 19.5 - j);
  model.update(u);
  const double tau5 = model.row_relaxation()[5];
  EXPECT_GT(tau5, 3 * nu + 0.5);
  EXPECT_LE(tau5, 3 * (nu + std::pow(model.outer_mixing_length(5), 2) * 1e-3) + 0.5 + 1e-15);
}

// The wall stress opposes the flow at both walls with magnitude u_tau^2.
TEST(WallModel, WallStressOpposesTheFlow) {
  const double nu = 1e-5;
  const MixingLengthWallModel model(10, nu);
  std::vector<double> bottom = {0.01, -0.01, 0.0}, top = {0.02, 0.0, -0.02};
  std::vector<double> ab, at;
  model.wall_accelerations(bottom, top, ab, at);
  const double u_tau = friction_velocity(0.01, 0.5, nu, WallModelParameters{});
  EXPECT_NEAR(ab[0], -u_tau * u_tau, 1e-6 * u_tau * u_tau);
  EXPECT_NEAR(ab[1], u_tau * u_tau, 1e-6 * u_tau * u_tau);
  EXPECT_EQ(ab[2], 0.0);
  EXPECT_LT(at[0], 0.0);
  EXPECT_GT(at[2], 0.0);
}

}  // namespace
}  // namespace pf::lbm
