// Tests of RunRecorder (PNG frames, MP4, VTK data + .pvd) and of the VTK XML writers.
#include "render/run_recorder.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "golden.hpp"
#include "render/test_pattern.hpp"
#include "video_probe.hpp"

namespace pf::render {
namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The test pattern of scene "demo" on nx x ny cells of 5 mm at time t.
TestPattern demo_frame(int nx, int ny, double time_s) {
  TestPatternOptions o;
  o.nx = nx;
  o.ny = ny;
  o.dx_m = 5e-3;
  o.time_s = time_s;
  TestPattern pattern(o);
  pattern.frame.scene_name = "demo";
  return pattern;
}

// An empty scratch folder of this name.
std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = testing::scratch_dir() / name;
  std::filesystem::remove_all(dir);
  return dir;
}

RenderOptions picture_of(int width, int height) {
  RenderOptions ro;
  ro.width = width;
  ro.height = height;
  return ro;
}

TEST(RunRecorder, WritesFramesVideoAndVtkData) {
  const auto dir = fresh_dir("recorder");
  const RenderOptions ro = picture_of(500, 100);
  {
    RunRecorder rec(dir, "demo", ro, VideoOptions{}, true, true);
    for (int n = 0; n < 4; ++n) rec.record(demo_frame(100, 20, 0.02 * n).frame);
    EXPECT_EQ(rec.frames_recorded(), 4);
    rec.finish();
    rec.finish();  // idempotent
    EXPECT_THROW(rec.record(TestPattern{}.frame), std::runtime_error);
  }
  EXPECT_TRUE(std::filesystem::exists(dir / "frames" / "frame_000000.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "frames" / "frame_000003.png"));
  EXPECT_EQ(read_png((dir / "frames" / "frame_000003.png").string()).width, 500);
  const auto p = testing::probe_video((dir / "demo.mp4").string());
  EXPECT_EQ(p.frames, 4);
  EXPECT_EQ(p.width, 500);

  const std::string pvd = slurp(dir / "vtk" / "demo.pvd");
  EXPECT_NE(pvd.find("file=\"demo_fluid_000003.vti\""), std::string::npos) << pvd;
  EXPECT_NE(pvd.find("part=\"1\" file=\"demo_particles_000000.vtp\""), std::string::npos) << pvd;
  EXPECT_NE(pvd.find("timestep=\"0.06\""), std::string::npos) << pvd;
  EXPECT_FALSE(std::filesystem::exists(dir / "vtk" / "demo.pvd.tmp"));
  const std::string vti = slurp(dir / "vtk" / "demo_fluid_000000.vti");
  EXPECT_NE(vti.find("<VTKFile type=\"ImageData\""), std::string::npos);
  EXPECT_NE(vti.find("WholeExtent=\"0 100 0 20 0 0\""), std::string::npos);
  for (const char* name : {"\"velocity\"", "\"density\"", "\"solid_fraction\""}) {
    EXPECT_NE(vti.find(name), std::string::npos) << name;
  }
  const std::string vtp = slurp(dir / "vtk" / "demo_particles_000000.vtp");
  EXPECT_NE(vtp.find("NumberOfPoints=\"5\""), std::string::npos);
  for (const char* name : {"\"id\"", "\"radius\"", "\"saltation_order\"", "\"velocity\""}) {
    EXPECT_NE(vtp.find(name), std::string::npos) << name;
  }
}

TEST(RunRecorder, UnwritableFolderThrowsWithItsName) {
  try {
    RunRecorder rec("/proc/pipeflow-no-such-dir", "x");
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/proc/pipeflow-no-such-dir"), std::string::npos);
  }
}

// A resumed run (RecorderOutputs::first_frame) numbers its VTK records on and keeps the
// collection's earlier ones: a run stopped after frame 2 (of 0..3, the checkpoint at 2) and
// resumed writes records 2 and 3 again, and the .pvd lists 0..3 once each, in order.
TEST(RunRecorder, AResumedRunContinuesTheVtkCollection) {
  const auto dir = fresh_dir("recorder_resumed");
  const RenderOptions ro = picture_of(200, 40);
  const auto record = [](RunRecorder& rec, int n) {
    rec.record(demo_frame(50, 10, 0.02 * n).frame);
  };
  RecorderOutputs files{false, false, true, 0, ""};
  {
    RunRecorder first(dir, "demo", ro, VideoOptions{}, files);
    for (int n = 0; n < 3; ++n) record(first, n);
  }
  files.first_frame = 2;
  {
    RunRecorder resumed(dir, "demo", ro, VideoOptions{}, files);
    for (int n = 2; n < 4; ++n) record(resumed, n);
    EXPECT_EQ(resumed.frames_recorded(), 4);
  }
  const std::vector<PvdEntry> entries = read_pvd_records_before(dir / "vtk" / "demo.pvd", 100);
  ASSERT_EQ(entries.size(), 8u);
  for (int n = 0; n < 4; ++n) {
    char index[16];
    std::snprintf(index, sizeof index, "%06d", n);
    EXPECT_EQ(entries[2 * n].file, std::string("demo_fluid_") + index + ".vti");
    EXPECT_EQ(entries[2 * n + 1].file, std::string("demo_particles_") + index + ".vtp");
    EXPECT_EQ(entries[2 * n + 1].part, 1);
    EXPECT_DOUBLE_EQ(entries[2 * n].time_s, 0.02 * n);
    EXPECT_TRUE(std::filesystem::exists(dir / "vtk" / entries[2 * n].file));
  }
  EXPECT_TRUE(read_pvd_records_before(dir / "vtk" / "missing.pvd", 10).empty());
  EXPECT_EQ(read_pvd_records_before(dir / "vtk" / "demo.pvd", 1).size(), 2u);
}

}  // namespace
}  // namespace pf::render
