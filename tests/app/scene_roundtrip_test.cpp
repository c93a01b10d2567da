// A good scene round-trips: loaded, echoed as JSON (as in summary.json),
// reloaded from that text, echoed again: the same (issue 6).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/scene_error.hpp"
#include "app/scene_json.hpp"
#include "app/scene_loader.hpp"
#include "engine/sim/simulation.hpp"

namespace pf::app {
namespace {

void expect_round_trip(const std::string& path) {
  const Scene first = load_scene(path);
  const nlohmann::json echo = scene_to_json(first);
  // YAML is a superset of JSON: the echo is itself a loadable scene.
  const Scene second = load_scene_text(echo.dump(2), path + " (echo)");
  EXPECT_EQ(scene_to_json(second), echo) << path;
}

TEST(SceneRoundTrip, EveryShippedSceneRoundTrips) {
  for (const auto& entry : std::filesystem::directory_iterator(std::string(PIPEFLOW_SOURCE_DIR) + "/scenes"))
    if (entry.path().extension() == ".yaml") expect_round_trip(entry.path().string());
}

// The lab's validation in 3D (scenes/pipe3d-lab.yaml): three 20 mm spheres fed 0.16 m apart into
// the 0.5 m period, evenly (0.5 / 3 m apart), with the 2D lab scene's spheres and contacts.
TEST(SceneRoundTrip, ThePipe3dLabSceneIsTheLabsSetUp) {
  const Scene lab = load_scene(std::string(PIPEFLOW_SOURCE_DIR) + "/scenes/pipe3d-lab.yaml");
  const Scene lab_2d = load_scene(std::string(PIPEFLOW_SOURCE_DIR) + "/scenes/validation-lab.yaml");
  const sim::SimulationConfig& c = lab.simulation;
  EXPECT_EQ(c.geometry, sim::Geometry::kPipe3d);
  EXPECT_EQ(c.particles.layout, sim::ParticleLayout::kFeed);
  EXPECT_EQ(sim::feed_count(c), 3);
  EXPECT_DOUBLE_EQ(c.lattice.dx_m, 0.002);
  EXPECT_DOUBLE_EQ(c.drive.target_bulk_velocity_m_s, 1.0);
  const nlohmann::json a = scene_to_json(lab), b = scene_to_json(lab_2d);
  EXPECT_EQ(a["contact"], b["contact"]);
  for (const char* key : {"diameter_m", "density_kg_m3", "first_x_m", "saltation_threshold_diameters"})
    EXPECT_EQ(a["particles"][key], b["particles"][key]) << key;
  EXPECT_EQ(a["pipe"], b["pipe"]);
  EXPECT_LE(lab.run.duration_s, 0.1);  // a few minutes by default; --set run.duration_s for more
}

TEST(SceneRoundTrip, SphereListWithZRoundTrips) {
  const Scene s = load_scene_text(R"(geometry: pipe3d
pipe: {length_m: 0.1, diameter_m: 0.05}
lattice: {dx_m: 0.002, dt_s: 1.0e-4}
particles:
  layout: list
  disks:
    - {x_m: 0.02, y_m: 0.01, diameter_m: 0.01, z_m: 0.005, vz_m_s: 0.1}
    - {x_m: 0.05, y_m: 0.025, diameter_m: 0.008}
)",
                                  "spheres.yaml");
  ASSERT_EQ(s.simulation.particles.disks.size(), 2u);
  EXPECT_DOUBLE_EQ(s.simulation.particles.disks[0].z_m, 0.005);
  EXPECT_DOUBLE_EQ(s.simulation.particles.disks[0].vz_m_s, 0.1);
  const nlohmann::json echo = scene_to_json(s);
  EXPECT_EQ(scene_to_json(load_scene_text(echo.dump(), "echo")), echo);
}

TEST(SceneRoundTrip, ExplicitDiskListRoundTrips) {
  const Scene s = load_scene_text(R"(particles:
  layout: list
  density_kg_m3: 1500
  disks:
    - {x_m: 0.1, y_m: 0.05, diameter_m: 0.01, vx_m_s: 0.2}
    - {x_m: 0.3, y_m: 0.02, diameter_m: 0.012}
contact: {friction: 0.5, rolling_model: epsd, rolling_friction: 0.1}
coupling: {weighting: solid_fraction, solid_velocity: with_rotation}
gravity_m_s2: [-1.0, -9.0]
output: {video: false, trail_s: 0.2, colour_map: viridis}
)",
                                  "list.yaml");
  ASSERT_EQ(s.simulation.particles.disks.size(), 2u);
  const nlohmann::json echo = scene_to_json(s);
  EXPECT_EQ(scene_to_json(load_scene_text(echo.dump(), "echo")), echo);
  EXPECT_EQ(echo["coupling"]["weighting"], "solid_fraction");
  EXPECT_EQ(echo["output"]["colour_map"], "viridis");
}

std::vector<SceneProblem> problems_of(const std::string& yaml) {
  try {
    load_scene_text(yaml, "t.yaml");
  } catch (const SceneError& e) {
    return e.problems();
  }
  return {};
}

TEST(SceneValidation, ParticleLargerThanThePipeIsRefused) {
  const auto p = problems_of("particles: {count: 1, diameter_m: 0.15}\n");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].key_path, "particles");
  EXPECT_NE(p[0].message.find("does not fit in the pipe"), std::string::npos) << p[0].message;
}

TEST(SceneValidation, ImpossibleDensityIsRefused) {
  const auto p = problems_of("particles: {count: 5, density_kg_m3: 90000}\n");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].key_path, "particles.density_kg_m3");
  EXPECT_NE(p[0].message.find("osmium"), std::string::npos) << p[0].message;
}

TEST(SceneValidation, OutOfRangeValueNamesTheRange) {
  const auto p = problems_of("contact: {restitution: 1.5}\n");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].key_path, "contact.restitution");
  EXPECT_NE(p[0].message.find("in (0, 1]"), std::string::npos) << p[0].message;
}

TEST(SceneValidation, OverlappingDisksAreRefusedBeforeAnyStep) {
  const auto p = problems_of(R"(particles:
  layout: list
  disks: [{x_m: 0.1, y_m: 0.05, diameter_m: 0.02}, {x_m: 0.11, y_m: 0.05, diameter_m: 0.02}]
)");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].key_path, "particles");
  EXPECT_NE(p[0].message.find("overlap"), std::string::npos) << p[0].message;
}

TEST(SceneValidation, DiskOutsideThePipeIsRefused) {
  const auto p = problems_of("particles:\n  layout: list\n  disks: [{x_m: 0.1, y_m: 0.2, diameter_m: 0.01}]\n");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].key_path, "particles");
}

// 3D spheres are checked as 2D disks are, in the pipe's geometry, each problem at the
// particles key with its line.
TEST(SceneValidation, SpheresThroughTheWallOrOverlappingAreRefused) {
  const std::string pipe = "geometry: pipe3d\npipe: {length_m: 0.1, diameter_m: 0.05}\n"
                           "lattice: {dx_m: 0.002, dt_s: 1.0e-4}\n";
  auto p = problems_of(pipe + "particles:\n  layout: list\n  disks: [{x_m: 0.02, y_m: 0.01, "
                              "diameter_m: 0.01, z_m: 0.02}]\n");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].key_path, "particles");
  EXPECT_EQ(p[0].line, 5);  // where the particles mapping starts
  EXPECT_NE(p[0].message.find("cuts the pipe wall"), std::string::npos) << p[0].message;
  p = problems_of(pipe + "particles:\n  layout: list\n  disks: [{x_m: 0.02, y_m: 0.01, "
                         "diameter_m: 0.01}, {x_m: 0.025, y_m: 0.01, diameter_m: 0.01}]\n");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NE(p[0].message.find("overlap"), std::string::npos) << p[0].message;
  p = problems_of(pipe + "particles: {count: 12, diameter_m: 0.01}\n");  // 12 x 15 mm > 0.1 m
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NE(p[0].message.find("the row needs"), std::string::npos) << p[0].message;
  p = problems_of(pipe + "particles: {count: 2, layout: bed}\n");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NE(p[0].message.find("bed is 2D only"), std::string::npos) << p[0].message;
}

TEST(SceneValidation, ZOfA2dDiskAndACountBesideAFeedAreRefused) {
  auto p = problems_of("particles:\n  layout: list\n  disks: [{x_m: 0.1, y_m: 0.05, "
                       "diameter_m: 0.01, z_m: 0.01}]\n");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].key_path, "particles.disks[0].z_m");
  EXPECT_NE(p[0].message.find("geometry: pipe3d"), std::string::npos) << p[0].message;
  p = problems_of("particles: {layout: feed, count: 3}\n");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].key_path, "particles.count");
  p = problems_of("particles: {layout: feed, feed_spacing_m: 0.015}\n");  // 33 beads of 20 mm
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NE(p[0].message.find("closer than their diameter"), std::string::npos) << p[0].message;
  EXPECT_TRUE(problems_of("particles: {layout: feed, feed_spacing_m: 0.16}\n").empty());
  p = problems_of("particles: {layout: feed, feed_spacing_m: 1.0e-300}\n");  // no int overflow
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NE(p[0].message.find("closer than their diameter"), std::string::npos) << p[0].message;
}

TEST(SceneValidation, NonPositiveStiffnessIsRefused) {
  const auto p = problems_of("contact: {normal_stiffness_N_m: 0}\n");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].key_path, "contact.normal_stiffness_N_m");
}

}  // namespace
}  // namespace pf::app
