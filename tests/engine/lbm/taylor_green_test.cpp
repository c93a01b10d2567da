// Taylor-Green vortex on a periodic box: the kinetic energy of
// u = U sin(kx) cos(ky), v = -U cos(kx) sin(ky) decays as exp(-4 nu k^2 t)
// (Taylor & Green 1937). The fitted viscosity must match (tau - 1/2)/3 within 1%,
// under float64 and float32 storage alike (float32 rounds the stored
// f_i - w_i to ~1e-7 of themselves: far below 1% of the energy decay).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/lbm/flow_diagnostics.hpp"
#include "engine/lbm/fluid_solver.hpp"

namespace pf::lbm {
namespace {

double fitted_viscosity(CollisionOperator op, double tau, double cs, double u0 = 0.01,
                        PopulationPrecision precision = PopulationPrecision::kFloat64) {
  const int n = 64;
  CollisionParameters p;
  p.op = op;
  p.tau0 = tau;
  p.smagorinsky_constant = cs;
  FluidSolver solver(n, n, p, BoundaryY::kPeriodic, StreamingScheme::kAa, precision);
  const double k = 2.0 * std::numbers::pi / n;
  const std::size_t cells = static_cast<std::size_t>(n) * n;
  std::vector<double> rho(cells), ux(cells), uy(cells);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const double x = i + 0.5, y = j + 0.5;
      const std::size_t c = static_cast<std::size_t>(j) * n + i;
      ux[c] = u0 * std::sin(k * x) * std::cos(k * y);
      uy[c] = -u0 * std::cos(k * x) * std::sin(k * y);
      // Pressure of the vortex, p = -rho U^2 (cos 2kx + cos 2ky) / 4, as density.
      rho[c] = 1.0 - 3.0 * u0 * u0 / 4.0 * (std::cos(2 * k * x) + std::cos(2 * k * y));
    }
  }
  solver.initialize_equilibrium(rho, ux, uy);
  MacroscopicFields m;
  const int t1 = 100, t2 = 600;
  for (int s = 0; s < t1; ++s) solver.step();
  solver.compute_macroscopic(m);
  const double e1 = flow_diagnostics(m).kinetic_energy;
  for (int s = t1; s < t2; ++s) solver.step();
  solver.compute_macroscopic(m);
  const double e2 = flow_diagnostics(m).kinetic_energy;
  return std::log(e1 / e2) / (4.0 * k * k * (t2 - t1));
}

TEST(TaylorGreen, BgkDecayGivesViscosity) {
  const double tau = 0.8, expected = (tau - 0.5) / 3.0;
  const double nu = fitted_viscosity(CollisionOperator::kBgk, tau, 0.0);
  std::printf("BGK: fitted nu %.6f, expected %.6f (%.3f%%)\n", nu, expected,
              100 * (nu / expected - 1));
  EXPECT_NEAR(nu / expected, 1.0, 0.01);
}

TEST(TaylorGreen, RegularizedDecayGivesViscosity) {
  const double tau = 0.8, expected = (tau - 0.5) / 3.0;
  const double nu = fitted_viscosity(CollisionOperator::kRegularized, tau, 0.0);
  std::printf("Regularized: fitted nu %.6f, expected %.6f (%.3f%%)\n", nu, expected,
              100 * (nu / expected - 1));
  EXPECT_NEAR(nu / expected, 1.0, 0.01);
}

TEST(TaylorGreen, Float32StorageDecayGivesViscosity) {
  const double tau = 0.8, expected = (tau - 0.5) / 3.0;
  for (auto op : {CollisionOperator::kBgk, CollisionOperator::kRegularized}) {
    const double nu = fitted_viscosity(op, tau, 0.0, 0.01, PopulationPrecision::kFloat32);
    const double nu64 = fitted_viscosity(op, tau, 0.0, 0.01);
    std::printf("float32, op %d: fitted nu %.8f, expected %.6f (%.3f%%), float64 %.8f\n",
                static_cast<int>(op), nu, expected, 100 * (nu / expected - 1), nu64);
    EXPECT_NEAR(nu / expected, 1.0, 0.01);
  }
}

TEST(TaylorGreen, SmagorinskyAddsViscosity) {
  // The LES can only add dissipation. The vortex's strain rate is
  // |S| ~ 2 U k, so at U = 0.05, C_s = 1 the eddy viscosity C_s^2 |S| is up to
  // 1e-2 against nu = 0.033: a clear rise (measured +16%; C_s = 0.3 gives +1.5%).
  const double tau = 0.6;
  for (auto op : {CollisionOperator::kBgk, CollisionOperator::kRegularized}) {
    const double plain = fitted_viscosity(op, tau, 0.0, 0.05);
    const double les = fitted_viscosity(op, tau, 1.0, 0.05);
    const double weaker = fitted_viscosity(op, tau, 0.3, 0.05);
    EXPECT_GT(les, plain * 1.05);
    EXPECT_GT(weaker, plain);
    EXPECT_LT(weaker, les);
  }
}

}  // namespace
}  // namespace pf::lbm
