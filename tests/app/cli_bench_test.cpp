// `pipeflow bench --bed-beads`: dense beds scaled in bead count with the pipe's length, each
// against the same lattice without beads (issue 16). Only the table's shape and its invariants are
// checked here; the numbers are a benchmark's (bench/README.md), not a test's.
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "tests/app/cli_runner.hpp"

namespace pf::app {
namespace {

using testing::run_pipeflow;
using testing::write_temp_file;

// A small bed: 10 beads of 4-6 mm in a 60 mm pipe of 30 mm, dx = 1 mm.
constexpr const char* kSmallBed = R"(name: small-bed
pipe: {length_m: 0.06, diameter_m: 0.03}
initial_flow: {velocity_m_s: 0.5, velocity_is: bulk}
particles:
  layout: bed
  count: 10
  bed: {size_distribution: uniform, min_diameter_m: 0.004, max_diameter_m: 0.006, seed: 3}
contact: {rolling_model: epsd, rolling_friction: 0.1}
)";

constexpr const char* kNoFluidBench = "bench --size 8x4 --threads 1 --seconds 0.001 --pipe 0 "
                                      "--dem-disks 0 --coupled '' --json ";

TEST(CliBench, BedBeadsScaleThePipeAndCompareWithTheFluidOnlyStep) {
  const std::string scene = write_temp_file("bench_bed.yaml", kSmallBed);
  const auto r = run_pipeflow(std::string(kNoFluidBench) + "--bed-scene " + scene +
                              " --bed-beads 10 --bed-beads 20 --bed-steps 3");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto rows = nlohmann::json::parse(r.output);
  std::vector<nlohmann::json> beds;
  for (const auto& row : rows)
    if (row["kernel"] == "dense_bed") beds.push_back(row);
  ASSERT_EQ(beds.size(), 2u) << r.output;
  EXPECT_EQ(beds[0]["beads"], 10);
  EXPECT_EQ(beds[1]["beads"], 20);
  // Twice the beads, twice the pipe: 60 then 120 cells along it, the same height.
  EXPECT_EQ(beds[0]["nx"], 60);
  EXPECT_EQ(beds[1]["nx"], 120);
  EXPECT_EQ(beds[0]["ny"], beds[1]["ny"]);
  for (const auto& bed : beds) {
    EXPECT_GT(bed["cost_over_fluid_only"].get<double>(), 1.0) << bed.dump();
    EXPECT_EQ(bed["rounds"], 4) << bed.dump();  // alternating rounds, each side's best kept
    double shares = 0;
    for (const auto& [phase, share] : bed["phase_share"].items()) shares += share.get<double>();
    EXPECT_NEAR(shares, 1.0, 1e-9);
  }
}

// The validation-like coupled row: a wall-modelled channel with three beads, and the same scene
// without them timed in the same run (issue 11: the particles' own cost beside the issue's ratio).
constexpr const char* kSmallCoupled = R"(name: small-coupled
pipe: {length_m: 0.06, diameter_m: 0.03}
fluid: {wall_model: mixing_length}
initial_flow: {velocity_m_s: 0.5}
particles: {count: 3, diameter_m: 0.006, first_x_m: 0.01}
output: {interval_s: 0.01, width: 160, height: 80}
)";

TEST(CliBench, CoupledRowComparesWithTheSceneWithoutParticles) {
  const std::string scene = write_temp_file("bench_coupled.yaml", kSmallCoupled);
  const auto r = run_pipeflow("bench --size 8x4 --threads 1 --seconds 0.001 --pipe 0 --dem-disks 0 "
                              "--json --coupled-steps 8 --coupled " + scene);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto rows = nlohmann::json::parse(r.output.substr(r.output.find('[')));
  const nlohmann::json* coupled = nullptr;
  for (const auto& row : rows)
    if (row["kernel"] == "coupled") coupled = &row;
  ASSERT_NE(coupled, nullptr) << r.output;
  const nlohmann::json& c = *coupled;
  EXPECT_EQ(c["particles"], 3);
  const double mlups = c["mlups"].get<double>(), free_mlups = c["particle_free_mlups"].get<double>();
  ASSERT_GT(free_mlups, 0.0);
  // The two ratios are of the same measurements (round-off only).
  EXPECT_NEAR(c["fraction_of_particle_free"].get<double>(), mlups / free_mlups, 1e-12 * mlups / free_mlups);
  EXPECT_NEAR(c["particle_free_fraction_of_fluid_kernel"].get<double>(),
              free_mlups / c["fluid_kernel_mlups"].get<double>(), 1e-12 * free_mlups);
  // The scene without particles has no particle phases, but the same fluid phase.
  EXPECT_EQ(c["particle_free_phase_us_per_step"]["map_particles"].get<double>(), 0.0);
  EXPECT_EQ(c["particle_free_phase_us_per_step"]["coupling"].get<double>(), 0.0);
  EXPECT_GT(c["particle_free_phase_us_per_step"]["fluid"].get<double>(), 0.0);
}

// On two threads a run draws its frames beside the loop, which meanwhile steps on one: the
// frames' overhead is the in-loop one times the throughput that one thread fewer loses.
TEST(CliBench, FramesDrawnBesideTheLoopCostTheStepsOneThreadFewerLoses) {
  const std::string scene = write_temp_file("bench_coupled_beside.yaml", kSmallCoupled);
  const auto r = run_pipeflow(
      "bench --size 8x4 --threads 1 --threads 2 --seconds 0.001 --pipe 0 "
      "--dem-disks 0 --json --coupled-steps 8 --coupled " +
      scene);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto rows = nlohmann::json::parse(r.output.substr(r.output.find('[')));
  std::vector<nlohmann::json> coupled;
  for (const auto& row : rows)
    if (row["kernel"] == "coupled") coupled.push_back(row);
  ASSERT_EQ(coupled.size(), 2u) << r.output;
  const nlohmann::json &one = coupled[0], &two = coupled[1];
  ASSERT_EQ(two["threads"], 2);
  if (!two.contains("frame_ms")) GTEST_SKIP() << "this build has no renderer";
  EXPECT_FALSE(one.contains("render_overhead_drawn_beside"));
  const double lost = std::max(0.0, 1.0 - one["mlups"].get<double>() / two["mlups"].get<double>());
  EXPECT_DOUBLE_EQ(two["render_overhead_drawn_beside"].get<double>(),
                   two["render_overhead_at_output_interval"].get<double>() * lost);
  EXPECT_DOUBLE_EQ(two["teaching_added_drawn_beside"].get<double>(),
                   two["teaching_added_to_run"].get<double>() * lost);
}

TEST(CliBench, BedBeadsNeedABedScene) {
  const std::string scene =
      write_temp_file("bench_not_bed.yaml", "particles: {count: 3, diameter_m: 0.02}\n");
  const auto r = run_pipeflow(std::string(kNoFluidBench) + "--bed-scene " + scene + " --bed-beads 10");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("needs a scene with particles.layout: bed"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace pf::app
