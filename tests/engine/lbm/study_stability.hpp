// The study-parameter stability run shared by the slow (float64) and long (float32) tables
// (docs/method.md section 3, issue 2): dx = 1 mm, dt = 1e-5 s, nu = 1e-6 m^2/s (tau0 = 0.50003),
// 500 x 100 cells, the power-law profile plus a seeded +-1e-3 V perturbation on u and v, no
// drive, 100 000 steps (1 s). Pass: no blow-up and max|u| <= 1.05 U_max at every step.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "engine/lbm/fluid_solver.hpp"
#include "engine/lbm/initial_profile.hpp"
#include "engine/sim/simulation_config.hpp"

namespace pf::lbm::testing {

struct StabilityCase {
  CollisionOperator op;
  double cs;
  double velocity_m_s;
  PopulationPrecision precision = PopulationPrecision::kFloat64;
};

inline double worst_speed_ratio(const StabilityCase& c) {
  CollisionParameters p;
  p.op = c.op;
  p.tau0 = 3.0 * 1e-5 + 0.5;
  p.smagorinsky_constant = c.cs;
  FluidSolver solver(500, 100, p, BoundaryY::kWalls, StreamingScheme::kAa, c.precision);
  PowerLawProfile profile;
  profile.centreline_velocity = c.velocity_m_s * 1e-5 / 1e-3;
  profile.perturbation = 1e-3;
  profile.seed = 42;
  MacroscopicFields m;
  power_law_fields(profile, 500, 100, m);
  solver.initialize_equilibrium(m.rho, m.ux, m.uy);
  double worst = 0;
  for (int s = 0; s < 100000; ++s) {
    const double ratio = std::sqrt(solver.step().max_speed2) / profile.centreline_velocity;
    if (!(ratio < 2.0)) return 1e9;  // NaN or runaway
    worst = std::max(worst, ratio);
  }
  return worst;
}

inline void expect_stable(const StabilityCase& c) {
  const double worst = worst_speed_ratio(c);
  std::printf("op %d, C_s %.2f, V %.1f m/s, %s: max|u| / U_max = %.4f\n", static_cast<int>(c.op),
              c.cs, c.velocity_m_s, c.precision == PopulationPrecision::kFloat32 ? "float32" : "float64",
              worst);
  EXPECT_LE(worst, 1.05);
}

inline std::string stability_case_name(const ::testing::TestParamInfo<StabilityCase>& info) {
  const StabilityCase& c = info.param;
  return std::string(c.op == CollisionOperator::kBgk ? "Bgk" : "Regularized") + "Cs" +
         std::to_string(static_cast<int>(std::lround(c.cs * 100))) + "V" +
         std::to_string(static_cast<int>(std::lround(c.velocity_m_s * 10))) +
         (c.precision == PopulationPrecision::kFloat32 ? "Float32" : "");
}

}  // namespace pf::lbm::testing
