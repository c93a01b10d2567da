// Stability of the 3D pipe with the near-wall model on (issue 13; README
// "Stability in 3D"): the cases of tests/engine/lbm/pipe_stability_long_test.cpp
// (the lab's D = 0.1 m at dx = 2 mm, a 0.1 m periodic section, nu = 1e-6 m^2/s,
// dt = 2e-5 s, the power-law start plus a seeded +-1e-3 U_max perturbation,
// no drive, 5000 steps; at dx = 1 mm dt = 1e-5 s on a 0.05 m section, the
// FineLattice cases) run through the time loop with the default operator
// and fluid.wall_model: mixing_length, the default of a pipe3d scene
// (docs/method.md section 9, "Near-wall treatment in 3D"). Pass: no blow-up
// and max|u| <= 1.05 U_max at every step, the 2D table's criterion.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "engine/lbm/numerical_blowup.hpp"
#include "engine/sim/pipe_simulation.hpp"

namespace pf::sim {
namespace {

constexpr int kSteps = 5000;

struct WallModelCase {
  double velocity_m_s;
  double dx_m;
  double dt_s() const { return 1e-2 * dx_m; }  // the study's lattice velocity, 0.01 V
};

// 50 planes at either spacing, as the cases without the model.
SimulationConfig lab_pipe_section(const WallModelCase& w) {
  SimulationConfig c;
  c.geometry = Geometry::kPipe3d;
  c.pipe.length_m = 50 * w.dx_m;
  c.pipe.diameter_m = 0.1;
  c.lattice.dx_m = w.dx_m;
  c.lattice.dt_s = w.dt_s();
  c.fluid.viscosity_m2_s = 1e-6;
  c.fluid.wall_model = lbm::WallModel::kMixingLength;
  c.initial_flow.velocity_m_s = w.velocity_m_s;
  c.initial_flow.velocity_is_bulk = false;
  c.initial_flow.perturbation = 1e-3;
  c.initial_flow.seed = 42;
  c.drive.mode = lbm::DriveMode::kNone;
  return c;
}

class PipeWallModelStability : public ::testing::TestWithParam<WallModelCase> {};

TEST_P(PipeWallModelStability, HoldsWithinFivePercentOfTheInitialPeak) {
  const WallModelCase& w = GetParam();
  PipeSimulation s(lab_pipe_section(w));
  const double centreline = w.velocity_m_s * w.dt_s() / w.dx_m;
  double worst = 0;
  int steps = 0;
  try {
    for (; steps < kSteps; ++steps) {
      s.step();
      worst = std::max(worst, s.last_max_speed() / centreline);
      if (!(worst < 2.0)) break;
    }
  } catch (const lbm::NumericalBlowup&) {
    worst = 1e9;
  }
  std::printf("3D default operator + mixing-length wall model, V %.1f m/s, dx %.0f mm: "
              "max|u| / U_max = %.4f over %d steps, bulk %.4g of U_max at the end\n",
              w.velocity_m_s, w.dx_m * 1e3, worst, steps, s.last_bulk_velocity() / centreline);
  EXPECT_LE(worst, 1.05);
}

std::string case_name(const ::testing::TestParamInfo<WallModelCase>& info) {
  std::string name = "V";
  name += std::to_string(static_cast<int>(std::lround(info.param.velocity_m_s * 10)));
  name += "Dx";
  name += std::to_string(static_cast<int>(std::lround(info.param.dx_m * 1e4)));
  return name;
}

INSTANTIATE_TEST_SUITE_P(StudyVelocities, PipeWallModelStability,
                         ::testing::Values(WallModelCase{1.0, 2e-3}, WallModelCase{2.0, 2e-3},
                                           WallModelCase{3.0, 2e-3}),
                         case_name);

INSTANTIATE_TEST_SUITE_P(FineLattice, PipeWallModelStability,
                         ::testing::Values(WallModelCase{1.0, 1e-3}, WallModelCase{2.0, 1e-3},
                                           WallModelCase{3.0, 1e-3}),
                         case_name);

}  // namespace
}  // namespace pf::sim
