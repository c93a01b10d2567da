// Body-force-driven plane Poiseuille flow between bounce-back walls.
// Reference: the analytic parabola u(y) = g y (H - y) / (2 nu) with the walls
// half a cell outside the first and last rows (Ginzburg & d'Humieres 2003 show
// half-way bounce-back is exact for this flow when tau is "magic"; elsewhere
// its error is second order). Under float32 storage (f_i - w_i in float32,
// docs/method.md section 3) the same bounds hold but for the magic-tau case,
// whose float64 error is round-off: there float32's floor applies.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/lbm/fluid_solver.hpp"

namespace pf::lbm {
namespace {

double poiseuille_l2_error(CollisionOperator op, double tau, int ny,
                           PopulationPrecision precision = PopulationPrecision::kFloat64) {
  const int nx = 4;
  CollisionParameters p;
  p.op = op;
  p.tau0 = tau;
  FluidSolver solver(nx, ny, p, BoundaryY::kWalls, StreamingScheme::kAa, precision);
  const std::size_t n = static_cast<std::size_t>(nx) * ny;
  std::vector<double> rho(n, 1.0), zero(n, 0.0);
  solver.initialize_equilibrium(rho, zero, zero);
  const double nu = (tau - 0.5) / 3.0;
  const double u_max = 0.02;
  const double g = 8.0 * nu * u_max / (ny * ny);
  solver.set_body_acceleration(g, 0.0);
  // Run for 8 viscous times H^2 / nu (decays the slowest mode by e^-79).
  const int steps = static_cast<int>(8.0 * ny * ny / nu);
  for (int s = 0; s < steps; ++s) solver.step();
  MacroscopicFields m;
  solver.compute_macroscopic(m);
  double err2 = 0, ref2 = 0;
  for (int j = 0; j < ny; ++j) {
    const double y = j + 0.5;
    const double exact = g * y * (ny - y) / (2.0 * nu);
    const double u = m.ux[static_cast<std::size_t>(j) * nx + 1];
    err2 += (u - exact) * (u - exact);
    ref2 += exact * exact;
  }
  return std::sqrt(err2 / ref2);
}

TEST(Poiseuille, BgkProfileMatchesParabola) {
  const double err = poiseuille_l2_error(CollisionOperator::kBgk, 0.8, 32);
  RecordProperty("relative_l2_error", std::to_string(err));
  std::printf("BGK tau=0.8 ny=32: relative L2 error %.3e\n", err);
  EXPECT_LT(err, 1e-2);  // issue 2's bound; measured ~1e-3 (see README)
}

TEST(Poiseuille, RegularizedProfileMatchesParabola) {
  const double err = poiseuille_l2_error(CollisionOperator::kRegularized, 0.8, 32);
  std::printf("Regularized tau=0.8 ny=32: relative L2 error %.3e\n", err);
  EXPECT_LT(err, 1e-2);
}

TEST(Poiseuille, MagicTauIsExactForBgk) {
  // Lambda = (tau - 1/2)^2 = 3/16 makes bounce-back exact for the parabola
  // (Ginzburg & d'Humieres 2003): only round-off and the residual transient remain.
  const double tau = 0.5 + std::sqrt(3.0 / 16.0);
  const double err = poiseuille_l2_error(CollisionOperator::kBgk, tau, 16);
  std::printf("BGK magic tau ny=16: relative L2 error %.3e\n", err);
  EXPECT_LT(err, 1e-9);
}

TEST(Poiseuille, Float32StorageProfilesMatchParabola) {
  for (auto op : {CollisionOperator::kBgk, CollisionOperator::kRegularized}) {
    const double err = poiseuille_l2_error(op, 0.8, 32, PopulationPrecision::kFloat32);
    std::printf("float32, op %d, tau=0.8 ny=32: relative L2 error %.3e\n", static_cast<int>(op), err);
    EXPECT_LT(err, 1e-2);  // the float64 bound: the discretisation error (~1e-3) dominates
  }
}

TEST(Poiseuille, Float32StorageMagicTauIsExactToItsRoundOff) {
  // The float32 floor: each stored f_i - w_i (|f_i - w_i| <= ~w_i 3 |u| ~ 7e-3 at
  // u_max = 0.02) is rounded to 2^-24 of itself, ~4e-10 per population. In a
  // steady state that rounding is the same every step, so it acts like a
  // force and accumulates over the viscous time H^2 / nu = 256 / 0.144 ~ 1.8e3
  // steps: at worst ~7e-7 in f, ~2e-6 in u, 1e-4 of u_max. That worst case is
  // the bound (measured 3e-6); it is still 7x below the discretisation error
  // of any non-magic tau above (7e-4 at tau = 0.8).
  const double tau = 0.5 + std::sqrt(3.0 / 16.0);
  const double err = poiseuille_l2_error(CollisionOperator::kBgk, tau, 16, PopulationPrecision::kFloat32);
  std::printf("float32 BGK magic tau ny=16: relative L2 error %.3e\n", err);
  EXPECT_LT(err, 1e-4);
}

}  // namespace
}  // namespace pf::lbm
