// Runs that survive (issue 7): SIGINT gives exit 130, a playable MP4, complete
// CSV rows and an interrupted summary, and `pipeflow resume` completes the run
// bit-identically, keeping the frame cadence of output.frame_interval_s; foreign
// checkpoints are refused; output failures stop the run with a clear message and
// keep the last good checkpoint.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "render/run_recorder.hpp"
#include "tests/app/cli_runner.hpp"

namespace pf::app {
namespace {

namespace fs = std::filesystem;
using testing::pipeflow_binary;
using testing::read_text;
using testing::run_pipeflow;
using testing::write_temp_file;

constexpr const char* kScene = R"(name: survive
pipe: {length_m: 0.1, diameter_m: 0.04}
initial_flow: {velocity_m_s: 1.0}
particles: {count: 3, diameter_m: 0.008, first_x_m: 0.02, gap_radii: 0}
run: {duration_s: 0.05}
output: {interval_s: 0.002, video: true, png_frames: false, width: 400, height: 160}
)";

std::string fresh_dir(const std::string& name) {
  const std::string dir = std::string(PIPEFLOW_BINARY_DIR) + "/tests/" + name;
  fs::remove_all(dir);
  return dir;
}

int video_frames(const std::string& path) {
  const std::string command = "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                              "stream=codec_name,nb_read_frames -of csv=p=0 " + path + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  char buffer[256] = {0};
  std::string out;
  while (pipe && std::fgets(buffer, sizeof buffer, pipe)) out += buffer;
  const int status = pipe ? pclose(pipe) : -1;
  if (status != 0 || out.rfind("h264,", 0) != 0) return -1;
  return std::stoi(out.substr(5));
}

bool rows_are_complete(const std::string& csv_path, std::size_t columns) {
  std::istringstream in(read_text(csv_path));
  std::string line;
  bool any = false;
  while (std::getline(in, line)) {
    if (static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) != columns - 1) return false;
    any = true;
  }
  return any && read_text(csv_path).back() == '\n';
}

// Starts pipeflow and sends SIGINT once it has written a few particle rows
// (header + 3 per output interval); returns its exit code.
int run_and_interrupt(const std::string& scene, const std::string& out) {
  return testing::run_and_interrupt(pipeflow_binary(), {"run", scene, "--out", out, "--quiet"},
                                    out + "/particles.csv", 12);
}

TEST(CliCheckpoint, SigintLeavesAPlayableRunThatResumeCompletesBitIdentically) {
  const std::string scene = write_temp_file("survive.yaml", kScene);
  const std::string straight = fresh_dir("survive_straight"), stopped = fresh_dir("survive_stopped");
  ASSERT_EQ(run_pipeflow("run " + scene + " --quiet --out " + straight).exit_code, 0);

  ASSERT_EQ(run_and_interrupt(scene, stopped), 130);
  const auto summary = nlohmann::json::parse(read_text(stopped + "/summary.json"));
  EXPECT_EQ(summary["status"], "interrupted");
  EXPECT_LT(summary["steps"].get<long>(), 5000);
  EXPECT_TRUE(fs::exists(stopped + "/checkpoint.pfck"));
  EXPECT_TRUE(rows_are_complete(stopped + "/particles.csv", 11));
  EXPECT_TRUE(rows_are_complete(stopped + "/flow.csv", 10));
  const int first_segment = video_frames(stopped + "/survive.mp4");
  EXPECT_GT(first_segment, 0) << "the MP4 of a stopped run must be playable";
  EXPECT_EQ(first_segment, summary["frames"].get<int>());

  const auto resumed = run_pipeflow("resume " + stopped + " --quiet");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_EQ(read_text(stopped + "/particles.csv"), read_text(straight + "/particles.csv"));
  EXPECT_EQ(read_text(stopped + "/flow.csv"), read_text(straight + "/flow.csv"));
  const auto final_summary = nlohmann::json::parse(read_text(stopped + "/summary.json"));
  EXPECT_EQ(final_summary["status"], "completed");
  EXPECT_EQ(final_summary["steps"], 5000);
  // The video continues in a second segment; together they hold every frame.
  EXPECT_EQ(first_segment + video_frames(stopped + "/survive.part2.mp4"),
            video_frames(straight + "/survive.mp4"));
  EXPECT_EQ(final_summary["particles"], nlohmann::json::parse(read_text(straight + "/summary.json"))["particles"]);
}

// output.frame_interval_s = 2 x output.interval_s through a stop and a resume: frames at every
// second sample of the whole run (t = 0, 4, ..., 48 ms: 13), numbered on from where the stop
// left them, each the same picture as the uninterrupted run's frame of that number, and the
// same VTK collection. The stopped run and its resume run on `threads` threads, the
// uninterrupted one on the environment's.
void expect_resume_keeps_the_frame_cadence_and_numbering(const std::string& threads) {
  const std::string scene = write_temp_file("survive_frames_" + threads + ".yaml", kScene);
  const std::string cadence = " --set output.frame_interval_s=0.004 --set output.png_frames=true "
                              "--set output.video=false --set output.vtk=true";
  const std::string straight = fresh_dir("frames_straight_" + threads),
                    stopped = fresh_dir("frames_stopped_" + threads);
  ASSERT_EQ(run_pipeflow("run " + scene + " --quiet --out " + straight + cadence).exit_code, 0);
  const long kFrames = 13;
  ASSERT_EQ(nlohmann::json::parse(read_text(straight + "/summary.json"))["frames"], kFrames);

  const int stop = testing::run_and_interrupt(
      pipeflow_binary(),
      {"run", scene, "--out", stopped, "--quiet", "--set", "output.frame_interval_s=0.004", "--set",
       "output.png_frames=true", "--set", "output.video=false", "--set", "output.vtk=true", "--set",
       "run.threads=" + threads},
      stopped + "/particles.csv", 12);
  ASSERT_EQ(stop, 130);
  const long first_part = nlohmann::json::parse(read_text(stopped + "/summary.json"))["frames"];
  EXPECT_GT(first_part, 0);
  EXPECT_LT(first_part, kFrames) << "the run must stop before its end";
  EXPECT_FALSE(fs::exists(stopped + "/frames/" + render::RunRecorder::frame_file_name(first_part)));

  const auto resumed = run_pipeflow("resume " + stopped + " --quiet");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_EQ(nlohmann::json::parse(read_text(stopped + "/summary.json"))["frames"], kFrames);
  EXPECT_EQ(read_text(stopped + "/particles.csv"), read_text(straight + "/particles.csv"));
  for (long k = 0; k < kFrames; ++k) {
    const std::string name = "/frames/" + render::RunRecorder::frame_file_name(k);
    ASSERT_TRUE(fs::exists(stopped + name)) << name;
    EXPECT_EQ(read_text(stopped + name), read_text(straight + name)) << name;
  }
  EXPECT_FALSE(fs::exists(stopped + "/frames/" + render::RunRecorder::frame_file_name(kFrames)));
  // The VTK collection too: the resumed run numbers its records on and keeps the first part's.
  EXPECT_EQ(read_text(stopped + "/vtk/survive.pvd"), read_text(straight + "/vtk/survive.pvd"));
  EXPECT_EQ(read_text(stopped + "/vtk/survive_fluid_000000.vti"),
            read_text(straight + "/vtk/survive_fluid_000000.vti"));
}

TEST(CliCheckpoint, ResumeKeepsTheFrameCadenceAndNumbering) {
  expect_resume_keeps_the_frame_cadence_and_numbering("1");
}

// On two threads the frames are drawn beside the time loop: the stop's checkpoint must count
// only the frames on disk, and the resumed run number on from them.
TEST(CliCheckpoint, ResumeKeepsTheFrameCadenceAndNumberingWithFramesDrawnBesideTheLoop) {
  expect_resume_keeps_the_frame_cadence_and_numbering("2");
}

TEST(CliCheckpoint, CheckpointOfAnotherSceneIsRefused) {
  const std::string scene = write_temp_file("survive_a.yaml", kScene);
  const std::string a = fresh_dir("survive_a"), b = fresh_dir("survive_b");
  ASSERT_EQ(run_and_interrupt(scene, a), 130);
  ASSERT_EQ(run_pipeflow("run " + scene + " --quiet --set fluid.viscosity_m2_s=2e-6 --out " + b +
                         " --set run.duration_s=0.001")
                .exit_code,
            0);
  fs::copy_file(a + "/checkpoint.pfck", b + "/checkpoint.pfck", fs::copy_options::overwrite_existing);
  const auto r = run_pipeflow("resume " + b + " --quiet");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("was written by scene hash"), std::string::npos) << r.output;
}

TEST(CliCheckpoint, ResumeWithoutARunFolderSaysSo) {
  const auto r = run_pipeflow("resume /nonexistent/run --quiet");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("scene.json: not found"), std::string::npos) << r.output;
}

TEST(CliOutputFailure, UncreatableOutputFolder) {
  const std::string scene = write_temp_file("survive_folder.yaml", kScene);
  const auto r = run_pipeflow("run " + scene + " --quiet --out /etc/hostname/run");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("cannot create output folder /etc/hostname/run"), std::string::npos) << r.output;
}

// `pipeflow ARGUMENTS` with every write past `kib` KiB failing with EFBIG, as on a full disk
// with ENOSPC; stdout and stderr together.
testing::CommandResult run_under_file_size_limit(int kib, const std::string& arguments) {
  // bash, whose ulimit -f counts KiB (sh's counts 512-byte blocks), then exec's pipeflow as
  // "$0" with run_pipeflow's arguments.
  return run_pipeflow(arguments, "bash -c 'ulimit -f " + std::to_string(kib) +
                                     "; trap \"\" XFSZ; exec \"$0\" \"$@\"' ");
}

TEST(CliOutputFailure, FullDiskStopsTheRunAndKeepsTheLastGoodCheckpoint) {
  // The checkpoint (~300 KB) fits under 448 KiB; particles.csv, written every step, grows past
  // the limit after ~1300 steps.
  const std::string scene = write_temp_file("survive_full.yaml", kScene);
  const std::string out = fresh_dir("survive_full");
  const auto r = run_under_file_size_limit(
      448, "run " + scene + " --quiet --out " + out +
               " --checkpoint-every 0.002 --set output.interval_s=1e-5 --set output.video=false");
  const std::string& output = r.output;
  EXPECT_EQ(r.exit_code, 1) << output;
  EXPECT_NE(output.find("cannot write " + out + "/particles.csv: File too large"), std::string::npos) << output;
  const auto summary = nlohmann::json::parse(read_text(out + "/summary.json"));
  EXPECT_EQ(summary["status"], "failed");
  // The last good checkpoint is intact: the run resumes from it once there is room.
  const auto resumed = run_pipeflow("resume " + out + " --quiet");
  EXPECT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_EQ(nlohmann::json::parse(read_text(out + "/summary.json"))["status"], "completed");
}

// A frame that cannot be written (a 20 KiB file-size limit: the first PNG, 12 KB, fits; the
// second, 33 KB, does not) fails the run with that one error, on one thread, where the loop draws
// its frames, and on two, where they are drawn beside it and the error is met at a later step,
// or, when it was the run's last frame, before the run would call itself completed.
void expect_a_frame_that_cannot_be_written_fails_the_run(const std::string& threads,
                                                         const std::string& duration_s) {
  const std::string out = fresh_dir("frame_too_large_" + threads + "_" + duration_s);
  const auto r = run_under_file_size_limit(
      20, std::string("run ") + PIPEFLOW_SOURCE_DIR + "/scenes/validation.yaml --quiet --out " +
              out + " --set run.duration_s=" + duration_s +
              " --set output.interval_s=0.001 --set output.video=false"
              " --set output.png_frames=true --set run.threads=" +
              threads);
  const std::string& output = r.output;
  EXPECT_EQ(r.exit_code, 1) << output;
  // Ours, one a line (libpng and VTK print their own "error" words first).
  std::istringstream lines(output);
  int errors = 0;
  for (std::string line; std::getline(lines, line);) errors += line.rfind("error: ", 0) == 0;
  EXPECT_EQ(errors, 1) << output;
  EXPECT_NE(output.find("frame_000001.png"), std::string::npos) << output;
  const auto summary = nlohmann::json::parse(read_text(out + "/summary.json"));
  EXPECT_EQ(summary["status"], "failed");
  EXPECT_NE(summary["error"].get<std::string>().find("frame_000001.png"), std::string::npos);
  EXPECT_EQ(summary["frames"], 1);
  // It stops at the failed frame's step (100) or, drawn beside the loop, at the next frame's at
  // the latest, which waits for the frame before it.
  EXPECT_GE(summary["steps"].get<long>(), 100);
  EXPECT_LE(summary["steps"].get<long>(), 200);
  EXPECT_TRUE(rows_are_complete(out + "/flow.csv", 10));
}

TEST(CliOutputFailure, AFrameThatCannotBeWrittenFailsTheRun) {
  expect_a_frame_that_cannot_be_written_fails_the_run("1", "0.003");
}
TEST(CliOutputFailure, AFrameDrawnBesideTheLoopThatCannotBeWrittenFailsTheRun) {
  expect_a_frame_that_cannot_be_written_fails_the_run("2", "0.003");
}
TEST(CliOutputFailure, ALastFrameDrawnBesideTheLoopThatCannotBeWrittenFailsTheRun) {
  expect_a_frame_that_cannot_be_written_fails_the_run("2", "0.001");
}

}  // namespace
}  // namespace pf::app

namespace pf::app {
namespace {

TEST(CliBlowUp, IsReportedWithWhereWhenAndWhyAndKeepsTheOutputs) {
  // BGK without LES or wall model at tau0 = 0.50003 and Mach 0.29: unstable within a few
  // hundred steps.
  const std::string scene = testing::write_temp_file("blowup.yaml", R"(name: blowup
pipe: {length_m: 0.1, diameter_m: 0.04}
fluid: {collision: bgk, smagorinsky_constant: 0, wall_model: none}
initial_flow: {velocity_m_s: 17, perturbation: 0.01}
run: {duration_s: 0.5}
output: {interval_s: 0.001, video: true, png_frames: false, width: 400, height: 160}
)");
  const std::string out = fresh_dir("blowup_run");
  const auto r = testing::run_pipeflow("run " + scene + " --quiet --checkpoint-every 0.001 --out " + out);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("numerical blow-up at step"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("Likely causes"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("tau0 = 0.50003"), std::string::npos) << r.output;
  const auto summary = nlohmann::json::parse(read_text(out + "/summary.json"));
  EXPECT_EQ(summary["status"], "failed");
  EXPECT_TRUE(rows_are_complete(out + "/flow.csv", 10));
  EXPECT_EQ(read_text(out + "/flow.csv").find("nan"), std::string::npos) << "no NaN rows written";
  EXPECT_GT(video_frames(out + "/blowup.mp4"), 0);
  EXPECT_TRUE(fs::exists(out + "/checkpoint.pfck")) << "the last good checkpoint stays";
}

}  // namespace
}  // namespace pf::app
