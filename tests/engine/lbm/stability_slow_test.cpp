// Stability at the study's real parameters (docs/method.md section 3, issue 2):
// dx = 1 mm, dt = 1e-5 s, nu = 1e-6 m^2/s (tau0 = 0.50003), 500 x 100 cells,
// the power-law profile plus a seeded +-1e-3 V perturbation on u and v, no
// drive, 100 000 steps (1 s). Pass: no blow-up and max|u| <= 1.05 U_max at
// every step. Without the perturbation the flow stays one-dimensional and
// every operator passes, which would prove nothing. The same cases under
// float32 storage (fluid.precision) must pass the same bound.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "engine/lbm/fluid_solver.hpp"
#include "engine/lbm/initial_profile.hpp"
#include "engine/sim/simulation_config.hpp"

namespace pf::lbm {
namespace {

struct StabilityCase {
  CollisionOperator op;
  double cs;
  double velocity_m_s;
  PopulationPrecision precision = PopulationPrecision::kFloat64;
};

double worst_speed_ratio(const StabilityCase& c) {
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

class SlowStudyStability : public ::testing::TestWithParam<StabilityCase> {};

TEST_P(SlowStudyStability, HoldsWithinFivePercentOfTheInitialPeak) {
  const double worst = worst_speed_ratio(GetParam());
  std::printf("op %d, C_s %.2f, V %.1f m/s, %s: max|u| / U_max = %.4f\n",
              static_cast<int>(GetParam().op), GetParam().cs, GetParam().velocity_m_s,
              GetParam().precision == PopulationPrecision::kFloat32 ? "float32" : "float64", worst);
  EXPECT_LE(worst, 1.05);
}

// The default operator (sim::FluidConfig) at the study's three velocities,
// and the study's BGK + LES at the C_s it needs at 3 m/s (measured table in README).
const sim::FluidConfig kDefault{};
INSTANTIATE_TEST_SUITE_P(
    StudyVelocities, SlowStudyStability,
    ::testing::Values(StabilityCase{kDefault.collision, kDefault.smagorinsky_constant, 1.0},
                      StabilityCase{kDefault.collision, kDefault.smagorinsky_constant, 2.0},
                      StabilityCase{kDefault.collision, kDefault.smagorinsky_constant, 3.0},
                      StabilityCase{CollisionOperator::kBgk, 0.2, 3.0},
                      StabilityCase{kDefault.collision, kDefault.smagorinsky_constant, 1.0,
                                    PopulationPrecision::kFloat32},
                      StabilityCase{kDefault.collision, kDefault.smagorinsky_constant, 2.0,
                                    PopulationPrecision::kFloat32},
                      StabilityCase{kDefault.collision, kDefault.smagorinsky_constant, 3.0,
                                    PopulationPrecision::kFloat32},
                      StabilityCase{CollisionOperator::kBgk, 0.2, 3.0, PopulationPrecision::kFloat32}),
    [](const ::testing::TestParamInfo<StabilityCase>& info) {
      const StabilityCase& c = info.param;
      return std::string(c.op == CollisionOperator::kBgk ? "Bgk" : "Regularized") + "Cs" +
             std::to_string(static_cast<int>(std::lround(c.cs * 100))) + "V" +
             std::to_string(static_cast<int>(std::lround(c.velocity_m_s * 10))) +
             (c.precision == PopulationPrecision::kFloat32 ? "Float32" : "");
    });

}  // namespace
}  // namespace pf::lbm
