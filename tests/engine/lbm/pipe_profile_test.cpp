// The round pipe's power-law profile (engine/lbm/pipe_profile.hpp).
// Reference: the area mean of (1 - r/R)^(1/n) over the circle is
// 2 n^2 / ((n + 1)(2n + 1)) (e.g. Schlichting, Boundary-Layer Theory, ch. 20),
// checked against a midpoint quadrature of 2 int_0^1 (1 - s)^(1/n) s ds to 1e-6;
// and the lattice's initial bulk velocity, set from V as the bulk, is V within
// 1% at 64 cells across (the mean over the cells differs from the area integral
// by the cells cut by the circle, O(dx / D)).
#include <gtest/gtest.h>

#include <cmath>

#include "engine/lbm/pipe_profile.hpp"

namespace pf::lbm {
namespace {

TEST(PipeProfile, BulkRatioIsTheAreaMean) {
  for (double n : {1.0, 4.6, 7.0}) {
    const int steps = 200000;
    double sum = 0;
    for (int i = 0; i < steps; ++i) {
      const double s = (i + 0.5) / steps;
      sum += 2.0 * std::pow(1.0 - s, 1.0 / n) * s / steps;
    }
    EXPECT_NEAR(pipe_power_law_bulk_ratio(n), sum, 1e-6) << n;
  }
}

PipeFluidSolver pipe(int nx, double diameter) {
  PipeLatticeParameters lattice;
  lattice.nx = nx;
  lattice.diameter = diameter;
  return PipeFluidSolver(lattice, CollisionParameters{});
}

TEST(PipeProfile, LatticeBulkVelocityMatchesTheGivenBulk) {
  const PipeFluidSolver solver = pipe(1, 64);
  PowerLawProfile profile;
  const double bulk = 0.05;
  profile.centreline_velocity = bulk / pipe_power_law_bulk_ratio(profile.exponent);
  PipeMacroscopic fields;
  pipe_power_law_fields(profile, solver, fields);
  double sum = 0;
  for (double u : fields.ux) sum += u;
  EXPECT_NEAR(sum / static_cast<double>(solver.fluid_cells()) / bulk, 1.0, 0.01);
}

TEST(PipeProfile, PerturbationIsSeededAndBounded) {
  const PipeFluidSolver solver = pipe(4, 10);
  PowerLawProfile profile;
  profile.centreline_velocity = 0.05;
  profile.perturbation = 0.01;
  PipeMacroscopic a, b;
  pipe_power_law_fields(profile, solver, a);
  pipe_power_law_fields(profile, solver, b);
  EXPECT_EQ(a.uy, b.uy);
  double largest = 0;
  for (double v : a.uz) largest = std::max(largest, std::abs(v));
  EXPECT_GT(largest, 0.0);
  EXPECT_LE(largest, 0.01 * 0.05);
}

}  // namespace
}  // namespace pf::lbm
