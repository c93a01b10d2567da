// Mass in the round pipe over 10 000 steps of a perturbed, forced flow with
// the LES on (issue 13: conserved to 1e-10). Reference: bulk collision,
// streaming and half-way bounce-back conserve sum f exactly, and the mass
// correction of the interpolated wall (pipe_fluid_solver.hpp) returns each
// link's gain against half-way bounce-back, so only round-off (about 1e-16 per
// cell and step) may change the total: relative drift below 1e-10. Without the
// correction the interpolated wall does change the mass, which the second test
// shows (drift above 1e-10), so the first cannot pass by accident.
// Under float32 storage the round-off is that of each stored f_i - w_i: at
// most 2^-25 of |f_i - w_i| <= ~5e-3 here, unbiased, so ~5e-10 per cell and
// step over its 19 populations, a random walk of sqrt(steps / cells) ~ 5 times
// that on the relative total (6 x ~70 cells): ~2e-9 (measured 1.1e-9; issue
// 13's 1e-10 holds for float64 only). The bound 1e-7 (one float32 epsilon, as
// 2D's) leaves margin for that and still catches a systematic leak: the
// uncorrected wall's drift under float32 is 5.6e-4.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "engine/lbm/pipe_fluid_solver.hpp"
#include "tests/engine/lbm/pipe_test_flows.hpp"

namespace pf::lbm {
namespace {

double relative_mass_drift(bool conserve_mass,
                           PopulationPrecision precision = PopulationPrecision::kFloat64) {
  PipeLatticeParameters lattice;
  lattice.nx = 6;
  lattice.diameter = 9.3;
  lattice.conserve_mass = conserve_mass;
  lattice.precision = precision;
  CollisionParameters collision;
  collision.op = CollisionOperator::kRegularized;
  collision.tau0 = 0.55;
  collision.smagorinsky_constant = 0.14;
  PipeFluidSolver solver(lattice, collision);
  testing::initialize_perturbed_flow(solver, 3, 0.03, 0.01);
  solver.set_body_acceleration({2e-5, 0, 0});
  double mass0 = 0, mass = 0;
  for (int s = 0; s < 10000; ++s) {
    const PipeStepTotals t = solver.step();
    if (s == 0) mass0 = t.mass;
    mass = t.mass;
  }
  return std::abs(mass / mass0 - 1.0);
}

TEST(PipeConservation, MassConservedOver10000Steps) {
  const double drift = relative_mass_drift(true);
  std::printf("relative mass drift with the correction: %.3e\n", drift);
  EXPECT_LT(drift, 1e-10);
}

TEST(PipeConservation, InterpolatedWallWithoutCorrectionLeaks) {
  const double drift = relative_mass_drift(false);
  std::printf("relative mass drift without the correction: %.3e\n", drift);
  EXPECT_GT(drift, 1e-10);
}

TEST(PipeConservation, Float32StorageMassConservedOver10000Steps) {
  const double drift = relative_mass_drift(true, PopulationPrecision::kFloat32);
  std::printf("float32 relative mass drift with the correction: %.3e\n", drift);
  EXPECT_LT(drift, 1e-7);
}

TEST(PipeConservation, Float32StorageInterpolatedWallWithoutCorrectionLeaks) {
  const double drift = relative_mass_drift(false, PopulationPrecision::kFloat32);
  std::printf("float32 relative mass drift without the correction: %.3e\n", drift);
  EXPECT_GT(drift, 1e-7);
}

}  // namespace
}  // namespace pf::lbm
