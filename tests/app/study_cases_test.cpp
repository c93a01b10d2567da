// Study cases (app/study_cases.hpp): the study's own full cases render every 0.1 s (the frames
// its reports show) and sample every 0.02 s, quick cases and cases with their own scene a frame
// at every sample; a finished case's frame times come from its summary's scene echo, one frame
// per sample for a folder written before output.frame_interval_s.
#include "app/study_cases.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

namespace pf::app {
namespace {

namespace fs = std::filesystem;

bool contains_override(const std::vector<std::string>& overrides, const std::string& one) {
  return std::find(overrides.begin(), overrides.end(), one) != overrides.end();
}

bool sets_frame_interval(const std::vector<std::string>& overrides) {
  return std::any_of(overrides.begin(), overrides.end(), [](const std::string& o) {
    return o.rfind("output.frame_interval_s=", 0) == 0;
  });
}

StudySettings study_settings(const fs::path& out_dir, bool quick) {
  StudySettings s;
  s.out_dir = out_dir.string();
  s.quick = quick;
  s.quiet = true;
  return s;
}

TEST(StudyCases, FullCasesRenderEveryTenthOfASecondAndSampleEveryFiftieth) {
  const StudyCases full(study_settings("unused", false));
  const std::vector<std::string> o = full.overrides({0.02, 1.0});
  EXPECT_TRUE(contains_override(o, "output.interval_s=0.02"));
  EXPECT_TRUE(contains_override(o, "output.frame_interval_s=0.1"));
  EXPECT_TRUE(contains_override(o, "run.duration_s=1.0"));
  // A case with its own scene keeps a frame at every sample.
  EXPECT_FALSE(sets_frame_interval(full.overrides({0.02, 1.0, "scenes/validation-lab.yaml"})));
}

TEST(StudyCases, QuickCasesKeepAFrameAtEverySample) {
  const StudyCases quick(study_settings("unused", true));
  const std::vector<std::string> o = quick.overrides({0.02, 1.0});
  EXPECT_TRUE(contains_override(o, "output.interval_s=0.01"));
  EXPECT_TRUE(contains_override(o, "output.frame_interval_s=0.01"));
  EXPECT_FALSE(sets_frame_interval(quick.overrides({0.02, 1.0, "scenes/dense-bed.yaml"})));
}

// A finished case as a run leaves it: summary.json with its scene's output keys, particles.csv
// with one bead sampled every 0.02 s up to 0.2 s.
void write_case(const fs::path& folder, const nlohmann::json& output) {
  fs::remove_all(folder);
  fs::create_directories(folder);
  const nlohmann::json summary = {{"status", "completed"},
                                  {"particles", nlohmann::json::array()},
                                  {"stable_velocity_rule", {{"steady", true}}},
                                  {"scene", {{"output", output}}}};
  std::ofstream(folder / "summary.json") << summary.dump(2);
  std::ofstream csv(folder / "particles.csv");
  csv << "time_s,id,x_m,y_m,vx_m_s\n";
  for (int k = 0; k <= 10; ++k) csv << 0.02 * k << ",1,0.1,0.01," << 0.01 * k << "\n";
}

TEST(StudyCases, FrameTimesComeFromTheSceneEcho) {
  const fs::path root = fs::path(PIPEFLOW_BINARY_DIR) / "tests" / "study_cases_frames";
  const StudyCases cases(study_settings(root, false));
  const CaseKey key{0.02, 1.0};
  write_case(cases.folder(key), {{"interval_s", 0.02}, {"frame_interval_s", 0.1}});
  const CaseResult now = cases.result(key);
  ASSERT_EQ(now.times_s.size(), 11u);
  ASSERT_EQ(now.frame_times_s.size(), 3u);  // 0, 0.1, 0.2 s
  EXPECT_DOUBLE_EQ(now.frame_times_s[1], now.times_s[5]);
  EXPECT_DOUBLE_EQ(now.frame_times_s[2], now.times_s[10]);

  write_case(cases.folder(key), {{"interval_s", 0.02}});  // written before the key existed
  const CaseResult before = cases.result(key);
  EXPECT_EQ(before.frame_times_s, before.times_s);
}

}  // namespace
}  // namespace pf::app
