// Mass conservation of the fused kernel with bounce-back walls, LES and forcing.
// Reference: bounce-back and every collision here conserve sum f exactly, so
// only round-off (~1e-16 per cell per step) may change the total. Under
// float32 storage the round-off is that of each stored f_i - w_i (2^-24 of
// |f_i - w_i| <= ~1e-2, unbiased): a random walk of ~1e-9 per cell per step,
// sqrt(steps / cells) ~ 1 times that on the relative total here; the bound
// 1e-7 (one float32 epsilon) leaves two orders of margin and still catches a
// systematic leak (a lost force or a wrong shift drifts by > 1e-5).
#include <gtest/gtest.h>

#include <cmath>

#include "engine/lbm/flow_diagnostics.hpp"
#include "engine/lbm/fluid_solver.hpp"
#include "engine/lbm/initial_profile.hpp"

namespace pf::lbm {
namespace {

double relative_mass_drift(CollisionOperator op, double cs,
                           PopulationPrecision precision = PopulationPrecision::kFloat64) {
  const int nx = 200, ny = 50;
  CollisionParameters p;
  p.op = op;
  p.tau0 = 0.5005;
  p.smagorinsky_constant = cs;
  FluidSolver solver(nx, ny, p, BoundaryY::kWalls, StreamingScheme::kAa, precision);
  PowerLawProfile profile;
  profile.centreline_velocity = 0.03;
  profile.perturbation = 1e-2;
  MacroscopicFields m;
  power_law_fields(profile, nx, ny, m);
  solver.initialize_equilibrium(m.rho, m.ux, m.uy);
  solver.set_body_acceleration(1e-7, 0.0);
  solver.compute_macroscopic(m);
  const double mass0 = flow_diagnostics(m).mass;
  for (int s = 0; s < 10000; ++s) solver.step();
  solver.compute_macroscopic(m);
  return std::abs(flow_diagnostics(m).mass / mass0 - 1.0);
}

TEST(MassConservation, BgkLesWithWallsOver10000Steps) {
  const double drift = relative_mass_drift(CollisionOperator::kBgk, 0.14);
  std::printf("BGK+LES relative mass drift over 10000 steps: %.3e\n", drift);
  EXPECT_LT(drift, 1e-10);
}

TEST(MassConservation, RegularizedLesWithWallsOver10000Steps) {
  const double drift = relative_mass_drift(CollisionOperator::kRegularized, 0.14);
  std::printf("Regularized+LES relative mass drift over 10000 steps: %.3e\n", drift);
  EXPECT_LT(drift, 1e-10);
}

TEST(MassConservation, Float32StorageRegularizedLesOver10000Steps) {
  const double drift =
      relative_mass_drift(CollisionOperator::kRegularized, 0.14, PopulationPrecision::kFloat32);
  std::printf("float32 Regularized+LES relative mass drift over 10000 steps: %.3e\n", drift);
  EXPECT_LT(drift, 1e-7);
}

TEST(StepTotals, MatchTheMacroscopicPass) {
  // The kernel's reduced mass is that of the state it streamed, i.e. what
  // compute_macroscopic sees before the step.
  CollisionParameters p;
  FluidSolver solver(30, 20, p);
  PowerLawProfile profile;
  profile.centreline_velocity = 0.05;
  profile.perturbation = 0.1;
  MacroscopicFields m;
  power_law_fields(profile, 30, 20, m);
  solver.initialize_equilibrium(m.rho, m.ux, m.uy);
  for (int s = 0; s < 10; ++s) solver.step();
  solver.compute_macroscopic(m);
  const FlowDiagnostics d = flow_diagnostics(m);
  const FluidStepTotals t = solver.step();
  EXPECT_NEAR(t.mass, d.mass, 1e-10);
  EXPECT_NEAR(std::sqrt(t.max_speed2), d.max_velocity, 1e-14);
}

}  // namespace
}  // namespace pf::lbm
