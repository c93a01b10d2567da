// Stability of the 3D pipe at the study's parameters (issue 13), on a short run:
// the lab's pipe diameter D = 0.1 m at dx = 2 mm (50 cells across), a 0.1 m
// periodic section (50 planes), nu = 1e-6 m^2/s, dt = 2e-5 s (the 2D study's
// lattice velocity, u = 0.01 V: tau0 = 0.500015), the power-law profile plus a
// seeded +-1e-3 U_max perturbation on u, v and w, no drive, 5000 steps (0.1 s;
// the 2D table ran 1 s). Pass: no blow-up and max|u| <= 1.05 U_max at every
// step, the 2D table's criterion (README "Stability at the study's parameters").
// Without the perturbation the flow stays axisymmetric and would prove nothing.
// FineLattice: the default operator at dx = 1 mm (100 cells across, dt = 1e-5 s,
// tau0 = 0.5000075) at the three velocities, on a 0.05 m section for the same 5000
// steps (0.05 s). Float32Storage: the default operator at dx = 2 mm under
// fluid.precision: float32 (docs/method.md section 9), the same cases.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "engine/lbm/pipe_fluid_solver.hpp"
#include "engine/lbm/pipe_profile.hpp"
#include "engine/sim/simulation_config.hpp"

namespace pf::lbm {
namespace {

constexpr double kDx = 2e-3, kDt = 2e-5, kViscosity = 1e-6;
constexpr int kSteps = 5000;

struct PipeStabilityCase {
  CollisionOperator op;
  double cs;
  double velocity_m_s;
  // The lattice spacing; dt scales with it (the same lattice velocity, tau0 - 1/2 halves with
  // dx), and the section keeps its 50 planes (0.05 m at dx = 1 mm: half the 2 mm section's length
  // for the same cost per plane ratio; the instability is a local one, of the near-wall cells).
  double dx_m = kDx;
  PopulationPrecision precision = PopulationPrecision::kFloat64;
  // The run's length; the 2D table's 1 s is 50 000 steps at dx = 2 mm.
  int steps = kSteps;
};

// The largest max|u| / U_max over the run (1e9 for a NaN or a runaway), and the step it ended.
struct StabilityOutcome {
  double worst = 0;
  int steps = 0;
};

StabilityOutcome run_case(const PipeStabilityCase& c) {
  PipeLatticeParameters lattice;
  lattice.nx = 50;
  lattice.diameter = 0.1 / c.dx_m;
  lattice.precision = c.precision;
  const double dt = kDt * c.dx_m / kDx;
  CollisionParameters p;
  p.op = c.op;
  p.tau0 = 0.5 + 3.0 * kViscosity * dt / (c.dx_m * c.dx_m);
  p.smagorinsky_constant = c.cs;
  PipeFluidSolver solver(lattice, p);
  PowerLawProfile profile;
  profile.centreline_velocity = c.velocity_m_s * dt / c.dx_m;
  profile.exponent = sim::InitialFlowConfig{}.exponent;
  profile.perturbation = 1e-3;
  profile.seed = 42;
  PipeMacroscopic m;
  pipe_power_law_fields(profile, solver, m);
  solver.initialize_equilibrium(m.rho, m.ux, m.uy, m.uz);
  StabilityOutcome out;
  for (int s = 0; s < c.steps; ++s) {
    const double ratio = std::sqrt(solver.step().max_speed2) / profile.centreline_velocity;
    out.steps = s + 1;
    if (!(ratio < 2.0)) {
      out.worst = 1e9;
      return out;
    }
    out.worst = std::max(out.worst, ratio);
    // A run longer than the table's 5000 steps reports its course, so that a slow rise (an
    // instability) can be told from the fluctuations of a flow turning turbulent.
    if (c.steps > kSteps && (s + 1) % 2500 == 0)
      std::printf("  step %d: max|u| / U_max = %.4f now, %.4f so far\n", s + 1, ratio, out.worst);
  }
  return out;
}

std::string case_name(const ::testing::TestParamInfo<PipeStabilityCase>& info) {
  const PipeStabilityCase& c = info.param;
  return std::string(c.op == CollisionOperator::kBgk ? "Bgk" : "Regularized") + "Cs" +
         std::to_string(static_cast<int>(std::lround(c.cs * 100))) + "V" +
         std::to_string(static_cast<int>(std::lround(c.velocity_m_s * 10))) +
         (c.dx_m == kDx ? "" : "Dx" + std::to_string(static_cast<int>(std::lround(c.dx_m * 1e4)))) +
         (c.precision == PopulationPrecision::kFloat32 ? "Float32" : "") +
         (c.steps == kSteps ? "" : "Steps" + std::to_string(c.steps));
}

void report(const PipeStabilityCase& c, const StabilityOutcome& o) {
  std::printf("3D op %s, C_s %.2f, V %.1f m/s, dx %.0f mm, %s: max|u| / U_max = %.4f over %d steps\n",
              c.op == CollisionOperator::kBgk ? "BGK" : "regularized", c.cs, c.velocity_m_s,
              c.dx_m * 1e3, precision_name(c.precision), o.worst, o.steps);
}

class SlowPipeStability : public ::testing::TestWithParam<PipeStabilityCase> {};

TEST_P(SlowPipeStability, HoldsWithinFivePercentOfTheInitialPeak) {
  const StabilityOutcome o = run_case(GetParam());
  report(GetParam(), o);
  EXPECT_LE(o.worst, 1.05);
}

// The default operator (sim::FluidConfig) at the study's three velocities.
const sim::FluidConfig kDefault{};
INSTANTIATE_TEST_SUITE_P(
    StudyVelocities, SlowPipeStability,
    ::testing::Values(PipeStabilityCase{kDefault.collision, kDefault.smagorinsky_constant, 1.0},
                      PipeStabilityCase{kDefault.collision, kDefault.smagorinsky_constant, 2.0},
                      PipeStabilityCase{kDefault.collision, kDefault.smagorinsky_constant, 3.0}),
    case_name);

// The study's finer lattice, dx = 1 mm (100 cells across; tau0 = 0.5000075).
INSTANTIATE_TEST_SUITE_P(
    FineLattice, SlowPipeStability,
    ::testing::Values(
        PipeStabilityCase{kDefault.collision, kDefault.smagorinsky_constant, 1.0, 1e-3},
        PipeStabilityCase{kDefault.collision, kDefault.smagorinsky_constant, 2.0, 1e-3},
        PipeStabilityCase{kDefault.collision, kDefault.smagorinsky_constant, 3.0, 1e-3}),
    case_name);

// The default operator at dx = 2 mm with float32 storage.
constexpr PopulationPrecision kFloat32 = PopulationPrecision::kFloat32;
INSTANTIATE_TEST_SUITE_P(
    Float32Storage, SlowPipeStability,
    ::testing::Values(
        PipeStabilityCase{kDefault.collision, kDefault.smagorinsky_constant, 1.0, kDx, kFloat32},
        PipeStabilityCase{kDefault.collision, kDefault.smagorinsky_constant, 2.0, kDx, kFloat32},
        PipeStabilityCase{kDefault.collision, kDefault.smagorinsky_constant, 3.0, kDx, kFloat32}),
    case_name);

// The rest of the README's 3D table (operator x C_s x V), which only reports:
// run with --gtest_also_run_disabled_tests --gtest_filter='*PipeStabilityTable*'.
class PipeStabilityTable : public ::testing::TestWithParam<PipeStabilityCase> {};

TEST_P(PipeStabilityTable, DISABLED_Reports) { report(GetParam(), run_case(GetParam())); }

INSTANTIATE_TEST_SUITE_P(
    OperatorsAndConstants, PipeStabilityTable,
    ::testing::Values(PipeStabilityCase{CollisionOperator::kBgk, 0.0, 1.0},
                      PipeStabilityCase{CollisionOperator::kBgk, 0.14, 1.0},
                      PipeStabilityCase{CollisionOperator::kBgk, 0.14, 2.0},
                      PipeStabilityCase{CollisionOperator::kBgk, 0.14, 3.0},
                      PipeStabilityCase{CollisionOperator::kBgk, 0.20, 1.0},
                      PipeStabilityCase{CollisionOperator::kBgk, 0.20, 2.0},
                      PipeStabilityCase{CollisionOperator::kBgk, 0.20, 3.0},
                      PipeStabilityCase{CollisionOperator::kRegularized, 0.10, 1.0},
                      PipeStabilityCase{CollisionOperator::kRegularized, 0.10, 2.0},
                      PipeStabilityCase{CollisionOperator::kRegularized, 0.10, 3.0}),
    case_name);

// The same operators at the finer dx = 1 mm.
INSTANTIATE_TEST_SUITE_P(
    OperatorsAndConstantsFine, PipeStabilityTable,
    ::testing::Values(PipeStabilityCase{CollisionOperator::kBgk, 0.0, 1.0, 1e-3},
                      PipeStabilityCase{CollisionOperator::kBgk, 0.14, 1.0, 1e-3},
                      PipeStabilityCase{CollisionOperator::kBgk, 0.14, 2.0, 1e-3},
                      PipeStabilityCase{CollisionOperator::kBgk, 0.14, 3.0, 1e-3},
                      PipeStabilityCase{CollisionOperator::kBgk, 0.20, 1.0, 1e-3},
                      PipeStabilityCase{CollisionOperator::kBgk, 0.20, 2.0, 1e-3},
                      PipeStabilityCase{CollisionOperator::kBgk, 0.20, 3.0, 1e-3},
                      PipeStabilityCase{CollisionOperator::kRegularized, 0.10, 1.0, 1e-3},
                      PipeStabilityCase{CollisionOperator::kRegularized, 0.10, 2.0, 1e-3},
                      PipeStabilityCase{CollisionOperator::kRegularized, 0.10, 3.0, 1e-3}),
    case_name);

// The 2D table's run length, 1 s (50 000 steps at dx = 2 mm), for the default operator: 2D's
// BGK blow-up came only at step 22 113, so a 5000-step run might miss a late one.
constexpr int kOneSecondSteps = 50000;
INSTANTIATE_TEST_SUITE_P(
    OneSecond, PipeStabilityTable,
    ::testing::Values(PipeStabilityCase{kDefault.collision, kDefault.smagorinsky_constant, 1.0, kDx,
                                        PopulationPrecision::kFloat64, kOneSecondSteps},
                      PipeStabilityCase{kDefault.collision, kDefault.smagorinsky_constant, 2.0, kDx,
                                        PopulationPrecision::kFloat64, kOneSecondSteps},
                      PipeStabilityCase{kDefault.collision, kDefault.smagorinsky_constant, 3.0, kDx,
                                        PopulationPrecision::kFloat64, kOneSecondSteps},
                      // 2 m/s rose from 1.000 to 1.052 over its last 5000 steps: where it goes on.
                      PipeStabilityCase{kDefault.collision, kDefault.smagorinsky_constant, 2.0, kDx,
                                        PopulationPrecision::kFloat64, 3 * kOneSecondSteps / 2}),
    case_name);

}  // namespace
}  // namespace pf::lbm
