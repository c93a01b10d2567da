// `pipeflow run` with a bed: the settling's outcome in summary.json, a warning when the bed
// has not come to rest before the flow starts, and a resume that does not settle the bed again
// but reports the first part's settling (issue 16).
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "tests/app/cli_runner.hpp"

namespace pf::app {
namespace {

using testing::pipeflow_binary;
using testing::read_text;
using testing::run_pipeflow;
using testing::write_temp_file;

// 40 beads of 4-6 mm, about three layers, in a 60 mm pipe of 30 mm, dx = 1 mm, with the dense-bed
// scene's soft contacts; one fluid step.
std::string small_bed(const std::string& settle_max, const std::string& duration_s = "1.0e-5",
                      const std::string& interval_s = "1.0e-5") {
  return R"(name: small-bed
pipe: {length_m: 0.06, diameter_m: 0.03}
initial_flow: {velocity_m_s: 0.5, velocity_is: bulk}
particles:
  layout: bed
  count: 40
  bed: {size_distribution: uniform, min_diameter_m: 0.004, max_diameter_m: 0.006, seed: 3)" +
         settle_max + R"(}
contact: {normal_stiffness_N_m: 7.5e5, tangential_stiffness_N_m: 7.5e5, rolling_model: epsd, rolling_friction: 0.1}
run: {duration_s: )" +
         duration_s + R"(}
output: {interval_s: )" +
         interval_s + R"(, png_frames: false, video: false}
)";
}

TEST(CliBedSettling, ABedThatHasNotComeToRestIsReportedAndTheRunGoesOn) {
  // The deposit's contacts start unloaded, so one check interval (1e-4 s) of settling is not
  // enough for rest (bed_settling.hpp).
  const std::string scene =
      write_temp_file("unsettled_bed.yaml", small_bed(", settle_max_s: 1.0e-4"));
  const auto r = run_pipeflow("run " + scene + " --quiet --out " + scene + ".out");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("warning: " + scene +
                          ": the bed did not come to rest within "
                          "particles.bed.settle_max_s = 0.0001 s"),
            std::string::npos)
      << r.output;
  const auto summary = nlohmann::json::parse(read_text(scene + ".out/summary.json"));
  EXPECT_FALSE(summary["bed"]["settling"]["at_rest"].get<bool>()) << summary.dump(2);
  EXPECT_GT(summary["bed"]["settling"]["max_speed_m_s"].get<double>(), 1e-6);
}

TEST(CliBedSettling, ASettledBedRunsWithoutAWarning) {
  const std::string scene = write_temp_file("settled_bed.yaml", small_bed(""));
  const auto r = run_pipeflow("run " + scene + " --quiet --out " + scene + ".out");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;
  const auto summary = nlohmann::json::parse(read_text(scene + ".out/summary.json"));
  EXPECT_TRUE(summary["bed"]["settling"]["at_rest"].get<bool>()) << summary.dump(2);
  EXPECT_LE(summary["bed"]["settling"]["max_speed_m_s"].get<double>(), 1e-6);
}

// Stopped by SIGINT after a few samples and resumed: the resumed part does not settle the bed
// again, so it has no settling of its own to warn about, and the finished run's summary reports
// the first part's settling and the same bed as the uninterrupted run's, bed.csv alike.
TEST(CliBedSettling, AResumedBedRunReportsTheFirstPartsSettling) {
  // settle_max_s: 1e-4, as above: the settling stops short of rest, which a resume that settled
  // again would warn of once more.
  const std::string scene =
      write_temp_file("resumed_bed.yaml", small_bed(", settle_max_s: 1.0e-4", "0.01", "0.001"));
  const std::string straight = scene + ".straight", stopped = scene + ".stopped";
  std::filesystem::remove_all(straight);
  std::filesystem::remove_all(stopped);
  ASSERT_EQ(run_pipeflow("run " + scene + " --quiet --out " + straight).exit_code, 0);
  // Header and 40 beads per sample: stopped after the third sample's rows.
  ASSERT_EQ(
      testing::run_and_interrupt(pipeflow_binary(), {"run", scene, "--out", stopped, "--quiet"},
                                 stopped + "/particles.csv", 121),
      130);
  const auto resumed = run_pipeflow("resume " + stopped + " --quiet");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_EQ(resumed.output.find("warning"), std::string::npos) << resumed.output;
  const auto a = nlohmann::json::parse(read_text(straight + "/summary.json"));
  const auto b = nlohmann::json::parse(read_text(stopped + "/summary.json"));
  EXPECT_EQ(b["status"], "completed");
  EXPECT_FALSE(b["bed"]["settling"]["at_rest"].get<bool>()) << b.dump(2);
  EXPECT_EQ(a["bed"], b["bed"]);
  EXPECT_EQ(read_text(stopped + "/bed.csv"), read_text(straight + "/bed.csv"));
  EXPECT_EQ(read_text(stopped + "/particles.csv"), read_text(straight + "/particles.csv"));
}

}  // namespace
}  // namespace pf::app
