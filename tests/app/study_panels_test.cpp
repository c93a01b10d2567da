// Study figure panels (issue 15): the frame picked for a time is the case's frame nearest to it,
// labelled with its own time, a frame missing on disk gives no panel, and a case rendered every
// n-th sample (output.frame_interval_s, the full study's 0.1 s against 0.02 s samples) still shows
// the frames of the same times as one rendered at every sample.
#include "app/study_panels.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "render/run_recorder.hpp"

namespace pf::app {
namespace {

namespace fs = std::filesystem;

// Samples every sample_s from t = 0, a frame (an empty file: only its name matters) at every
// samples_per_frame-th of them, as a run writes them.
CaseResult case_with_frames(const fs::path& folder, int samples, double sample_s,
                            long samples_per_frame = 1) {
  fs::remove_all(folder);
  fs::create_directories(folder / "frames");
  CaseResult r;
  r.folder = folder.string();
  for (int k = 0; k < samples; ++k) r.times_s.push_back(sample_s * k);
  r.frame_times_s = frame_times(r.times_s, samples_per_frame);
  for (std::size_t k = 0; k < r.frame_times_s.size(); ++k)
    std::ofstream(folder / "frames" / render::RunRecorder::frame_file_name(static_cast<long>(k)))
        << "png";
  return r;
}

// The index k of frames/frame_k.png.
long frame_index(const PanelFrame& frame) {
  return std::stol(fs::path(frame.png).stem().string().substr(std::string("frame_").size()));
}

TEST(StudyPanels, PicksTheFrameNearestToTheTime) {
  const fs::path dir = fs::path(PIPEFLOW_BINARY_DIR) / "tests" / "panels_case";
  const CaseResult r = case_with_frames(dir, 6, 0.02);  // frames at 0, 0.02, ..., 0.10 s
  const auto at = case_frame_at(r, 0.049, "V = 1 m/s");
  ASSERT_TRUE(at.has_value());
  // Labelled with the time of the frame shown, not the time asked for.
  EXPECT_EQ(at->label, "V = 1 m/s, t = 0.04 s");
  EXPECT_EQ(fs::path(at->png).filename(), "frame_000002.png");  // 0.04 s, nearer than 0.06 s
  EXPECT_EQ(fs::path(case_frame_at(r, 5.0, "")->png).filename(), "frame_000005.png");
  fs::remove(dir / "frames" / "frame_000003.png");
  EXPECT_FALSE(case_frame_at(r, 0.06, "").has_value());
  EXPECT_FALSE(case_frame_at(CaseResult{}, 0.0, "").has_value());
}

TEST(StudyPanels, FrameTimesAreEveryNthSampleFromTheFirst) {
  const std::vector<double> samples = {0.0, 0.02, 0.04, 0.06, 0.08, 0.10, 0.12};
  EXPECT_EQ(frame_times(samples, 1), samples);
  EXPECT_EQ(frame_times(samples, 5), (std::vector<double>{0.0, 0.10}));
  EXPECT_EQ(frame_times(samples, 3), (std::vector<double>{0.0, 0.06, 0.12}));
  EXPECT_TRUE(frame_times({}, 5).empty());
}

// The full study: 1.0 s sampled every 0.02 s. The reports' panels (Report::figure_panels: five
// times to the end and the middle) pick, from frames every 0.1 s, frames of the very times they
// picked when every sample had its frame; the frame numbers are those of the sparser film.
TEST(StudyPanels, AFrameIntervalOfFiveSamplesShowsTheSameTimesAsBefore) {
  const fs::path root = fs::path(PIPEFLOW_BINARY_DIR) / "tests";
  const CaseResult every_sample = case_with_frames(root / "panels_every_sample", 51, 0.02);
  const CaseResult every_fifth = case_with_frames(root / "panels_every_fifth", 51, 0.02, 5);
  ASSERT_EQ(every_fifth.frame_times_s.size(), 11u);  // 0, 0.1, ..., 1.0 s
  const double end_s = every_sample.times_s.back();
  std::vector<double> shown = panel_times(end_s, 5);
  shown.push_back(end_s / 2);
  for (double t : shown) {
    const auto before = case_frame_at(every_sample, t, "");
    const auto now = case_frame_at(every_fifth, t, "");
    ASSERT_TRUE(before && now) << t;
    EXPECT_DOUBLE_EQ(every_fifth.frame_times_s[frame_index(*now)],
                     every_sample.frame_times_s[frame_index(*before)])
        << "t = " << t;
    EXPECT_EQ(frame_index(*now) * 5, frame_index(*before)) << "t = " << t;
  }
}

TEST(StudyPanels, TimesAreSpreadEvenlyUpToTheEnd) {
  const std::vector<double> t = panel_times(1.0, 5);
  ASSERT_EQ(t.size(), 5u);
  EXPECT_DOUBLE_EQ(t.front(), 0.2);
  EXPECT_DOUBLE_EQ(t.back(), 1.0);
}

}  // namespace
}  // namespace pf::app
