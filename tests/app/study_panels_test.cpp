// Study figure panels (issue 15): the frame picked for a time is the case's output sample
// nearest to it, and a frame missing on disk gives no panel.
#include "app/study_panels.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "render/run_recorder.hpp"

namespace pf::app {
namespace {

namespace fs = std::filesystem;

CaseResult case_with_frames(const fs::path& folder, int frames) {
  fs::remove_all(folder);
  fs::create_directories(folder / "frames");
  CaseResult r;
  r.folder = folder.string();
  for (int k = 0; k < frames; ++k) {
    r.times_s.push_back(0.02 * k);
    std::ofstream(folder / "frames" / render::RunRecorder::frame_file_name(k)) << "png";
  }
  return r;
}

TEST(StudyPanels, PicksTheSampleNearestToTheTime) {
  const fs::path dir = fs::path(PIPEFLOW_BINARY_DIR) / "tests" / "panels_case";
  const CaseResult r = case_with_frames(dir, 6);  // samples at 0, 0.02, ..., 0.10 s
  const auto at = case_frame_at(r, 0.049, "V = 1 m/s");
  ASSERT_TRUE(at.has_value());
  EXPECT_EQ(at->label, "V = 1 m/s");
  EXPECT_EQ(fs::path(at->png).filename(), "frame_000002.png");  // 0.04 s, nearer than 0.06 s
  EXPECT_EQ(fs::path(case_frame_at(r, 5.0, "")->png).filename(), "frame_000005.png");
  fs::remove(dir / "frames" / "frame_000003.png");
  EXPECT_FALSE(case_frame_at(r, 0.06, "").has_value());
  EXPECT_FALSE(case_frame_at(CaseResult{}, 0.0, "").has_value());
}

TEST(StudyPanels, TimesAreSpreadEvenlyUpToTheEnd) {
  const std::vector<double> t = panel_times(1.0, 5);
  ASSERT_EQ(t.size(), 5u);
  EXPECT_DOUBLE_EQ(t.front(), 0.2);
  EXPECT_DOUBLE_EQ(t.back(), 1.0);
}

}  // namespace
}  // namespace pf::app
