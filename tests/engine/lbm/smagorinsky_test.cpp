// The Smagorinsky closed form and its C_s = 0 limit (docs/method.md section 3).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "engine/lbm/collision.hpp"
#include "engine/lbm/fluid_solver.hpp"
#include "engine/lbm/initial_profile.hpp"

namespace pf::lbm {
namespace {

TEST(Smagorinsky, ClosedFormGivesEddyViscosityOfTheStrainRate) {
  // Reference: for a strain rate S the BGK non-equilibrium stress is
  // Pi = -2 rho c_s^2 tau* S (Chapman-Enskog), and the Smagorinsky model
  // nu_t = (C_s Delta)^2 |S|, |S| = sqrt(2 S:S), Delta = 1, means
  // tau* = tau0 + 3 C_s^2 |S|. Build Pi from a chosen S and check the closed form.
  const double tau0 = 0.50003, cs = 0.14, rho = 1.02;
  const double sxx = 2e-3, sxy = -3.5e-3, syy = -2e-3;
  const double s_norm = std::sqrt(2.0 * (sxx * sxx + syy * syy + 2 * sxy * sxy));
  const double expected_tau = tau0 + 3.0 * cs * cs * s_norm;
  const double c = -2.0 * rho * kCs2 * expected_tau;
  const StressNeq pi{c * sxx, c * sxy, c * syy};
  EXPECT_NEAR(smagorinsky_tau(tau0, cs, pi, rho), expected_tau, 1e-14);
}

TEST(Smagorinsky, NeverBelowMolecularTau) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> d(-0.1, 0.1);
  for (int k = 0; k < 100000; ++k) {
    const StressNeq pi{d(rng), d(rng), d(rng)};
    const double tau0 = 0.5 + std::abs(d(rng)) * 1e-2;
    EXPECT_GE(smagorinsky_tau(tau0, 0.2, pi, 1.0 + d(rng)), tau0);
    EXPECT_EQ(smagorinsky_tau(tau0, 0.0, pi, 1.0), tau0);
  }
}

void expect_les_off_is_bgk(CollisionOperator op) {
  // C_s = 0 through the LES code path must reproduce the plain operator bit
  // for bit. The LES kernel is chosen whenever C_s != 0, so compare the
  // kernels directly: tau* from C_s = 0 equals tau0 exactly.
  const int nx = 64, ny = 32;
  CollisionParameters plain;
  plain.op = op;
  plain.tau0 = 0.50003;
  CollisionParameters les = plain;
  les.smagorinsky_constant = 1e-300;  // selects the LES kernel; 18 C_s^2 underflows to 0
  FluidSolver a(nx, ny, plain), b(nx, ny, les);
  PowerLawProfile profile;
  profile.centreline_velocity = 0.02;
  profile.perturbation = 1e-2;
  MacroscopicFields m;
  power_law_fields(profile, nx, ny, m);
  a.initialize_equilibrium(m.rho, m.ux, m.uy);
  b.initialize_equilibrium(m.rho, m.ux, m.uy);
  for (int s = 0; s < 500; ++s) {
    a.step();
    b.step();
  }
  EXPECT_EQ(a.post_collision_populations(), b.post_collision_populations());
}

TEST(Smagorinsky, ZeroConstantIsBgkBitForBit) { expect_les_off_is_bgk(CollisionOperator::kBgk); }

TEST(Smagorinsky, ZeroConstantIsRegularizedBitForBit) {
  expect_les_off_is_bgk(CollisionOperator::kRegularized);
}

}  // namespace
}  // namespace pf::lbm
