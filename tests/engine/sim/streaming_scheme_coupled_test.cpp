// The coupled run under the AA pattern and under the pull kernel: the IMB
// writes its solid term where each scheme's kernel left a covered cell's
// collided populations, the mixing-length wall model reads the streamed
// velocity of the wall rows, and the closed box's end walls are a static
// IMB solid. Both schemes evaluate the same arithmetic on the same values,
// so the runs agree to round-off.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "tests/engine/sim/sim_test_configs.hpp"

namespace pf::sim {
namespace {

// Populations O(0.1), positions and velocities O(0.01-0.1) in SI: round-off
// is far below 1e-12. A load sums some hundred covered cells' exchanges whose
// terms are larger than the sum: 1e-9 of its size.
constexpr double kRoundOff = 1e-12;
constexpr double kLoadRoundOff = 1e-9;

SimulationConfig coupled_pipe() {
  SimulationConfig c = testing::viscous_box(120, 40, lbm::BoundaryY::kWalls);
  c.fluid.viscosity_m2_s = 1e-4;  // tau0 = 0.503: the LES and the wall model both act
  c.fluid.smagorinsky_constant = 0.14;
  c.fluid.wall_model = lbm::WallModel::kMixingLength;
  c.initial_flow.velocity_m_s = 0.5;
  c.initial_flow.perturbation = 1e-2;
  c.drive.mode = lbm::DriveMode::kBulkVelocity;
  c.drive.target_bulk_velocity_m_s = 0.5;
  c.drive.response_time_s = 1e-3;
  c.gravity_m_s2 = {0.0, -9.81};
  c.particles.density_kg_m3 = 2650;
  // One disk across the periodic seam, one against the bottom wall.
  c.particles.disks = {{0.002, 0.020, 0.010, 0.1, 0.0}, {0.060, 0.0055, 0.010, 0.0, 0.0},
                       {0.090, 0.030, 0.008, -0.1, 0.05}};
  return c;
}

SimulationConfig closed_box() {
  SimulationConfig c = coupled_pipe();
  c.pipe.ends = PipeEnds::kWalls;
  c.drive.mode = lbm::DriveMode::kNone;
  c.particles.disks = {{0.050, 0.020, 0.010, 0.2, 0.0}};
  return c;
}

void expect_same_runs(SimulationConfig config, long steps) {
  config.fluid.streaming = lbm::StreamingScheme::kPull;
  Simulation pull(config);
  config.fluid.streaming = lbm::StreamingScheme::kAa;
  Simulation aa(config);
  for (long s = 1; s <= steps; ++s) {
    pull.step();
    aa.step();
    const std::vector<double> fp = pull.fluid().post_collision_populations();
    const std::vector<double> fa = aa.fluid().post_collision_populations();
    double worst = 0;
    for (std::size_t k = 0; k < fp.size(); ++k) worst = std::max(worst, std::abs(fp[k] - fa[k]));
    ASSERT_LT(worst, kRoundOff) << "populations after step " << s;
    ASSERT_EQ(pull.last_loads().size(), aa.last_loads().size());
    for (std::size_t b = 0; b < pull.last_loads().size(); ++b) {
      const imb::BodyLoad& p = pull.last_loads()[b];
      const imb::BodyLoad& a = aa.last_loads()[b];
      const double scale = std::abs(p.fx) + std::abs(p.fy) + 1e-30;
      ASSERT_LT(std::abs(p.fx - a.fx) + std::abs(p.fy - a.fy), kLoadRoundOff * scale)
          << "load on body " << b << " after step " << s;
    }
  }
  const auto dp = pull.particles()->disks();
  const auto da = aa.particles()->disks();
  for (std::size_t k = 0; k < dp.size(); ++k) {
    EXPECT_LT((dp[k].position_m - da[k].position_m).norm(), kRoundOff) << "disk " << k;
    EXPECT_LT((dp[k].velocity_m_s - da[k].velocity_m_s).norm(), kRoundOff) << "disk " << k;
  }
  EXPECT_LT(std::abs(pull.last_bulk_velocity() - aa.last_bulk_velocity()), kRoundOff);
}

TEST(StreamingSchemeCoupled, PipeWithWallModelLesDriveAndParticlesAgrees) {
  expect_same_runs(coupled_pipe(), 41);
}

TEST(StreamingSchemeCoupled, ClosedBoxWithStaticEndWallsAgrees) { expect_same_runs(closed_box(), 41); }

}  // namespace
}  // namespace pf::sim
