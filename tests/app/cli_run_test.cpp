// `pipeflow run` end to end on a small water-only scene: outputs exist and hold
// what the scene asked for; --set reaches the engine; output.frame_interval_s renders every n-th
// sample of the validation scene and a value that is no multiple stops the run; a film drawn
// beside the time loop on two threads is the one-thread run's.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/app/cli_runner.hpp"

namespace pf::app {
namespace {

using testing::read_text;
using testing::run_pipeflow;
using testing::write_temp_file;

constexpr const char* kSmallScene = R"(name: small
pipe: {length_m: 0.06, diameter_m: 0.02}
initial_flow: {velocity_m_s: 0.5}
run: {duration_s: 0.002}
output: {interval_s: 0.0005}
)";

TEST(CliRun, WritesFlowCsvAndSummary) {
  const std::string scene = write_temp_file("small.yaml", kSmallScene);
  const std::string out = scene + ".run";
  const auto r = run_pipeflow("run " + scene + " --quiet --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto summary = nlohmann::json::parse(read_text(out + "/summary.json"));
  EXPECT_EQ(summary["status"], "completed");
  EXPECT_EQ(summary["lattice"]["nx"], 60);
  EXPECT_EQ(summary["lattice"]["ny"], 20);
  EXPECT_EQ(summary["steps"], 200);
  EXPECT_NEAR(summary["sim_time_s"].get<double>(), 0.002, 1e-12);
  // Rows at t = 0, 0.5, 1.0, 1.5, 2.0 ms plus the header.
  std::ifstream csv(out + "/flow.csv");
  std::string line;
  int lines = 0;
  while (std::getline(csv, line)) ++lines;
  EXPECT_EQ(lines, 6);
}

TEST(CliRun, SetOverrideReachesTheEngine) {
  const std::string scene = write_temp_file("small_set.yaml", kSmallScene);
  const std::string out = scene + ".run";
  // nu = 3e-6 m^2/s on dx = 1 mm, dt = 1e-5 s: tau0 = 3 * 3e-5 + 0.5 = 0.50009.
  const auto r = run_pipeflow("run " + scene + " --quiet --set fluid.viscosity_m2_s=3e-6 --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto summary = nlohmann::json::parse(read_text(out + "/summary.json"));
  EXPECT_NEAR(summary["lattice"]["tau0"].get<double>(), 0.50009, 1e-12);
  EXPECT_DOUBLE_EQ(summary["scene"]["fluid"]["viscosity_m2_s"].get<double>(), 3e-6);
}

// How many files in `folder` have names that start with `prefix` and end with `extension`.
int files_in(const std::filesystem::path& folder, const std::string& prefix,
             const std::string& extension) {
  int n = 0;
  if (!std::filesystem::is_directory(folder)) return 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(prefix, 0) == 0 && entry.path().extension() == extension) ++n;
  }
  return n;
}

// output.frame_interval_s = 2 x output.interval_s on the validation scene: every sample in the
// CSVs, a frame (PNG and the recorder's VTK files) at every second sample, numbered from 0.
TEST(CliRun, FramesEveryFrameIntervalAndCsvRowsEveryOutputInterval) {
  const std::string out = std::string(PIPEFLOW_BINARY_DIR) + "/tests/frame_interval_run";
  std::filesystem::remove_all(out);
  const auto r = run_pipeflow(std::string("run ") + PIPEFLOW_SOURCE_DIR +
                              "/scenes/validation.yaml --quiet --out " + out +
                              " --set run.duration_s=0.004 --set output.interval_s=0.001"
                              " --set output.frame_interval_s=0.002 --set output.video=false"
                              " --set output.png_frames=true --set output.vtk=true"
                              " --set run.threads=1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // Samples at t = 0, 1, 2, 3, 4 ms (five beads each) under the header; frames at 0, 2, 4 ms.
  EXPECT_EQ(testing::count_lines(out + "/flow.csv"), 6);
  EXPECT_EQ(testing::count_lines(out + "/particles.csv"), 1 + 5 * 5);
  EXPECT_EQ(files_in(out + "/frames", "frame_", ".png"), 3);
  for (const char* frame : {"frame_000000.png", "frame_000001.png", "frame_000002.png"})
    EXPECT_TRUE(std::filesystem::exists(out + "/frames/" + frame)) << frame;
  EXPECT_EQ(files_in(out + "/vtk", "validation_fluid_", ".vti"), 3);
  const auto summary = nlohmann::json::parse(read_text(out + "/summary.json"));
  EXPECT_EQ(summary["frames"], 3);
  EXPECT_DOUBLE_EQ(summary["scene"]["output"]["frame_interval_s"].get<double>(), 0.002);
  // The echo that `pipeflow resume` reads carries the cadence too.
  const auto echo = nlohmann::json::parse(read_text(out + "/scene.json"));
  EXPECT_DOUBLE_EQ(echo["output"]["frame_interval_s"].get<double>(), 0.002);
  EXPECT_DOUBLE_EQ(echo["output"]["interval_s"].get<double>(), 0.001);
}

// On two threads the frames are drawn beside the time loop (app/background_film_recorder.hpp),
// which runs on one thread while a frame is drawn: the run must write what a one-thread run
// writes, byte for byte (the CSVs, every PNG and VTK file, the MP4). Only the summary (wall
// times) and the scene echo (run.threads) differ.
TEST(CliRun, AFilmDrawnBesideTheTimeLoopOnTwoThreadsIsTheOneThreadRunsByteForByte) {
  const auto run_on = [](int threads) {
    const std::string out =
        std::string(PIPEFLOW_BINARY_DIR) + "/tests/film_beside_loop_" + std::to_string(threads);
    std::filesystem::remove_all(out);
    const auto r = run_pipeflow(std::string("run ") + PIPEFLOW_SOURCE_DIR +
                                "/scenes/validation.yaml --quiet --out " + out +
                                " --set run.duration_s=0.004 --set output.interval_s=0.001"
                                " --set output.png_frames=true --set output.video=true"
                                " --set output.vtk=true --set run.threads=" +
                                std::to_string(threads));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return out;
  };
  const std::string one = run_on(1), two = run_on(2);
  int compared = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(one)) {
    if (!entry.is_regular_file()) continue;
    const std::filesystem::path relative = std::filesystem::relative(entry.path(), one);
    if (relative == "summary.json" || relative == "scene.json") continue;
    const std::filesystem::path other = std::filesystem::path(two) / relative;
    ASSERT_TRUE(std::filesystem::exists(other)) << relative;
    EXPECT_TRUE(read_text(entry.path().string()) == read_text(other.string()))
        << relative << " differs";
    ++compared;
  }
  // flow.csv, particles.csv, the MP4, 5 PNGs and per frame a .vti and a .vtp, and the .pvd.
  EXPECT_EQ(files_in(two + "/frames", "frame_", ".png"), 5);
  EXPECT_GE(compared, 3 + 5 + 2 * 5 + 1);
  const auto summary = nlohmann::json::parse(read_text(two + "/summary.json"));
  EXPECT_EQ(summary["frames"], 5);
}

TEST(CliRun, AFrameIntervalThatIsNoMultipleStopsTheRunBeforeAnyStep) {
  const std::string scene = write_temp_file("small_frames.yaml", kSmallScene);
  const auto r = run_pipeflow("run " + scene + " --quiet --out " + scene +
                              ".run --set output.frame_interval_s=0.0012");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--set output.frame_interval_s: output.frame_interval_s: expected a "
                          "whole multiple"),
            std::string::npos)
      << r.output;
}

}  // namespace
}  // namespace pf::app
