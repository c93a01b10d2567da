// `pipeflow film` and `sweep --film` (issue 15): a comparison film has one frame per frame of the
// longest run (a shorter run holds its last frame) and the size of the stacked panels; each
// panel of its lossless frames (--png-frames) is that run's own PNG frame pixel for pixel; and
// in the MP4 as ffmpeg decodes it (H.264 yuv420p is lossy: thin iso-lines lose their chroma, so
// no pixel tolerance holds) each panel is nearer, in RMSE, to its own run's frame than to the
// other run's. ffprobe and ffmpeg are the independent readers of the MP4.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <utility>

#include "render/image.hpp"
#include "render/image_compare.hpp"
#include "render/run_recorder.hpp"
#include "tests/app/cli_runner.hpp"
#include "tests/render/video_probe.hpp"

namespace pf::app {
namespace {

namespace fs = std::filesystem;
using testing::run_pipeflow;
using testing::write_temp_file;

// 320 x 128 frames every 2 ms: `frames` frames (t = 0 included).
std::string tiny_scene(const std::string& name, double velocity, int frames) {
  return "name: " + name + R"(
pipe: {length_m: 0.08, diameter_m: 0.03}
initial_flow: {velocity_m_s: )" + std::to_string(velocity) + R"(}
particles: {count: 2, diameter_m: 0.006, first_x_m: 0.02}
run: {duration_s: )" + std::to_string(0.002 * (frames - 1)) + R"(}
output: {interval_s: 0.002, video: false, png_frames: true, width: 320, height: 128}
)";
}

// ComparisonLayout's defaults: a 30-pixel label strip over each panel, 6 white rows between.
constexpr int kLabel = 30, kGap = 6, kPanelW = 320, kPanelH = 128;
int panel_top(int k) { return kLabel + k * (kPanelH + kGap + kLabel); }

render::Image decoded_frame(const std::string& mp4, int index, const std::string& png) {
  const std::string cmd = "ffmpeg -v error -y -i '" + mp4 + "' -vf 'select=eq(n\\," +
                          std::to_string(index) + ")' -vsync 0 -frames:v 1 '" + png + "'";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  return render::read_png(png);
}

render::Image rows(const render::Image& image, int y0, int height) {
  render::Image out(image.width, height);
  for (int y = 0; y < height; ++y)
    std::copy_n(image.pixel(0, y0 + y), std::size_t(image.width) * 3, out.pixel(0, y));
  return out;
}

render::Image run_frame(const fs::path& run_dir, long index) {
  return render::read_png((run_dir / "frames" / render::RunRecorder::frame_file_name(index)).string());
}

render::Image panel(const render::Image& film_frame, int k) {
  return rows(film_frame, panel_top(k), kPanelH);
}

// The lossless film frame: exactly the run's frame.
void expect_panel_is(const render::Image& film_frame, int k, const fs::path& run_dir, long index) {
  const render::CompareResult r = render::compare_images(panel(film_frame, k), run_frame(run_dir, index));
  EXPECT_TRUE(r.match && r.differing_pixels == 0 && r.max_channel_difference == 0)
      << "panel " << k << " vs " << run_dir << " frame " << index << ": " << r.summary();
}

// The decoded MP4 frame: nearer to its own run's frame than to the other's.
void expect_decoded_panel_nearest(const render::Image& decoded, int k, const fs::path& own,
                                  const fs::path& other, long index) {
  const double to_own = render::compare_images(panel(decoded, k), run_frame(own, index)).rmse;
  const double to_other = render::compare_images(panel(decoded, k), run_frame(other, index)).rmse;
  EXPECT_LT(to_own, to_other) << "panel " << k << " frame " << index;
}

TEST(CliFilm, StacksTheRunsFrameByFrameAndHoldsTheShorterOnesLastFrame) {
  const std::string a = write_temp_file("film_a.yaml", tiny_scene("slow", 0.5, 3));
  const std::string b = write_temp_file("film_b.yaml", tiny_scene("fast", 1.0, 4));
  const fs::path out = fs::path(a).parent_path() / "film_out";
  fs::remove_all(out);
  const auto r = run_pipeflow("film " + a + " " + b + " --png-frames --quiet --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string mp4 = (out / "film.mp4").string();
  const auto probe = render::testing::probe_video(mp4);
  EXPECT_EQ(probe.frames, 4);  // the longer run's
  EXPECT_EQ(probe.width, kPanelW);
  EXPECT_EQ(probe.height, panel_top(1) + kPanelH);
  EXPECT_TRUE(fs::exists(out / "film.png"));

  const fs::path slow = out / "slow", fast = out / "fast";
  for (long k = 0; k < 4; ++k) {
    const render::Image frame = render::read_png((out / "film_frames" /
                                                  render::RunRecorder::frame_file_name(k)).string());
    EXPECT_EQ(frame.height, probe.height);
    expect_panel_is(frame, 0, slow, std::min(k, 2L));  // the 3-frame run holds its last
    expect_panel_is(frame, 1, fast, k);
  }
  for (int k : {1, 2}) {
    const render::Image decoded = decoded_frame(mp4, k, (out / "decoded.png").string());
    expect_decoded_panel_nearest(decoded, 0, slow, fast, k);
    expect_decoded_panel_nearest(decoded, 1, fast, slow, k);
  }

  // The finished folders again, with labels: the same frames, nothing is run.
  const fs::path again = out / "again";
  const auto r2 = run_pipeflow("film " + (out / "slow").string() + " " + (out / "fast").string() +
                               " --label 'V = 0.5 m/s' --label 'V = 1 m/s' --quiet --out " +
                               again.string());
  ASSERT_EQ(r2.exit_code, 0) << r2.output;
  EXPECT_EQ(render::testing::probe_video((again / "film.mp4").string()).frames, 4);
  EXPECT_FALSE(fs::exists(again / "slow"));
}

TEST(CliFilm, BadInputsAreRefusedWithOneClearError) {
  const std::string a = write_temp_file("film_one.yaml", tiny_scene("one", 0.5, 2));
  auto r = run_pipeflow("film " + a + " --quiet --out /tmp/pipeflow-film-none");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("at least two"), std::string::npos) << r.output;
  r = run_pipeflow("film " + a + " " + a + " --label x --quiet --out /tmp/pipeflow-film-none");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--label"), std::string::npos) << r.output;
  r = run_pipeflow("film " + a + " /tmp --quiet --out /tmp/pipeflow-film-none");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("scene.json"), std::string::npos) << r.output;
}

// Film frame k is frame k of each run: runs that render at different cadences would put
// different times side by side, so they are refused before any of them runs.
TEST(CliFilm, RunsOfDifferentFrameIntervalsAreRefusedBeforeAnyRuns) {
  std::string sparse_scene = tiny_scene("sparse", 0.5, 3);
  const std::string every_sample = "png_frames: true";
  sparse_scene.replace(sparse_scene.find(every_sample), every_sample.size(),
                       "png_frames: true, frame_interval_s: 0.004");
  const std::string a = write_temp_file("film_dense.yaml", tiny_scene("dense", 0.5, 3));
  const std::string b = write_temp_file("film_sparse.yaml", sparse_scene);
  const fs::path out = fs::path(a).parent_path() / "film_mixed";
  fs::remove_all(out);
  const auto r = run_pipeflow("film " + a + " " + b + " --quiet --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("renders a frame every 0.002 s and " + b + " every 0.004 s"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("expected one output.frame_interval_s"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out / "dense")) << "nothing runs";
}

// `sweep --film` of a 3-frame tiny scene over `vary` (KEY=V1,V2) into a fresh folder: the
// command's result and the folder.
std::pair<testing::CommandResult, std::string> film_sweep(const std::string& file,
                                                          const std::string& name,
                                                          const std::string& vary) {
  const std::string scene = write_temp_file(file, tiny_scene(name, 0.5, 3));
  const std::string out = scene + ".out";
  fs::remove_all(out);
  return {
      run_pipeflow("sweep " + scene + " --vary " + vary + " --film --jobs 2 --quiet --out " + out),
      out};
}

// A sweep over the frame interval still writes its results, but no film of them.
TEST(CliFilm, SweepOverTheFrameIntervalWritesNoFilm) {
  const auto [r, out] =
      film_sweep("film_sweep_cadence.yaml", "swc", "output.frame_interval_s=0.002,0.004");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("expected one output.frame_interval_s"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(out + "/sweep.csv"));
  EXPECT_FALSE(fs::exists(out + "/film.mp4"));
}

TEST(CliFilm, SweepWritesTheFilmOfItsCases) {
  const auto [r, out] = film_sweep("film_sweep.yaml", "sw", "initial_flow.velocity_m_s=0.5,1.0");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto probe = render::testing::probe_video(out + "/film.mp4");
  EXPECT_EQ(probe.frames, 3);
  EXPECT_EQ(probe.height, panel_top(1) + kPanelH);
  const render::Image first = decoded_frame(out + "/film.mp4", 1, out + "/decoded_1.png");
  expect_decoded_panel_nearest(first, 0, fs::path(out) / "case_000", fs::path(out) / "case_001", 1);
  expect_decoded_panel_nearest(first, 1, fs::path(out) / "case_001", fs::path(out) / "case_000", 1);
}

}  // namespace
}  // namespace pf::app
