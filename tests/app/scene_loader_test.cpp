// Scene loading: each kind of bad input gets its own clear message with file,
// line, key and what was expected (issue 2, issue 6).
#include "app/scene_loader.hpp"

#include <gtest/gtest.h>

#include "app/scene_error.hpp"

namespace pf::app {
namespace {

std::vector<SceneProblem> problems_of(const std::string& yaml,
                                      const std::vector<SceneOverride>& overrides = {}) {
  try {
    load_scene_text(yaml, "test.yaml", overrides);
  } catch (const SceneError& e) {
    return e.problems();
  }
  return {};
}

TEST(SceneLoader, DefaultsWhenSectionsAreMissing) {
  const Scene s = load_scene_text("name: bare\n", "bare.yaml");
  EXPECT_EQ(s.name, "bare");
  EXPECT_DOUBLE_EQ(s.simulation.fluid.viscosity_m2_s, 1e-6);
  EXPECT_DOUBLE_EQ(s.simulation.pipe.diameter_m, 0.1);
  EXPECT_DOUBLE_EQ(s.simulation.lattice.thickness_m, s.simulation.lattice.dx_m);
}

TEST(SceneLoader, NegativeViscosityNamesLineKeyAndExpectation) {
  const auto p = problems_of("name: x\nfluid:\n  viscosity_m2_s: -1.0e-6\n");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].line, 3);
  EXPECT_EQ(p[0].key_path, "fluid.viscosity_m2_s");
  EXPECT_NE(p[0].message.find("positive number (m^2/s)"), std::string::npos) << p[0].message;
  EXPECT_NE(p[0].format().find("test.yaml:3:"), std::string::npos) << p[0].format();
}

TEST(SceneLoader, UnknownKeySuggestsTheNearestKnownOne) {
  const auto p = problems_of("fluid:\n  viscosty_m2_s: 1.0e-6\n");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].line, 2);
  EXPECT_EQ(p[0].key_path, "fluid.viscosty_m2_s");
  EXPECT_NE(p[0].message.find("did you mean 'viscosity_m2_s'"), std::string::npos) << p[0].message;
}

TEST(SceneLoader, BedSettlingDampingDefaultsToPfcsValueAndStaysBelowOne) {
  const std::string bed = "particles:\n  layout: bed\n  count: 10\n  bed:\n";
  EXPECT_DOUBLE_EQ(load_scene_text(bed + "    seed: 1\n", "bed.yaml")
                       .simulation.particles.settling.local_damping,
                   0.7);
  EXPECT_DOUBLE_EQ(load_scene_text(bed + "    settle_damping: 0\n", "bed.yaml")
                       .simulation.particles.settling.local_damping,
                   0.0);
  const auto p = problems_of(bed + "    settle_damping: 1.0\n");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].line, 5);
  EXPECT_EQ(p[0].key_path, "particles.bed.settle_damping");
  EXPECT_NE(p[0].message.find("[0, 0.95]"), std::string::npos) << p[0].message;
}

TEST(SceneLoader, RemapDistanceDefaultsToTheExactMapAndStaysBelowHalfACell) {
  EXPECT_DOUBLE_EQ(load_scene_text("name: x\n", "x.yaml").simulation.coupling.remap_distance, 0.0);
  EXPECT_DOUBLE_EQ(load_scene_text("coupling:\n  remap_distance_cells: 0.05\n", "x.yaml")
                       .simulation.coupling.remap_distance,
                   0.05);
  const auto p = problems_of("coupling:\n  remap_distance_cells: 0.7\n");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].line, 2);
  EXPECT_EQ(p[0].key_path, "coupling.remap_distance_cells");
  EXPECT_NE(p[0].message.find("[0, 0.5]"), std::string::npos) << p[0].message;
}

TEST(SceneLoader, WrongTypeSaysWhatWasExpected) {
  const auto p = problems_of("pipe:\n  length_m: long\n");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].key_path, "pipe.length_m");
  EXPECT_NE(p[0].message.find("got 'long'"), std::string::npos) << p[0].message;
}

TEST(SceneLoader, PerspectiveViewIsForTheRoundPipeOnly) {
  const auto p = problems_of("output:\n  perspective_view: true\n");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].key_path, "output.perspective_view");
  EXPECT_EQ(p[0].line, 2);
  EXPECT_NE(p[0].message.find("needs geometry: pipe3d"), std::string::npos) << p[0].message;
  const Scene s = load_scene_text(
      "geometry: pipe3d\noutput: {perspective_view: true, perspective_height: 150}\n", "p.yaml");
  EXPECT_TRUE(s.output.render.perspective_view);
  EXPECT_EQ(s.output.render.perspective_height, 150);
  EXPECT_EQ(s.output.render.frame_height(), s.output.render.height + 150);
}

TEST(SceneLoader, SyntaxErrorHasALine) {
  const auto p = problems_of("fluid:\n  viscosity_m2_s: [1, 2\n");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_GT(p[0].line, 0);
  EXPECT_NE(p[0].message.find("YAML syntax error"), std::string::npos);
}

TEST(SceneLoader, ReportsEveryProblemAtOnce) {
  const auto p = problems_of("fluid:\n  viscosity_m2_s: -1\n  density_kg_m3: heavy\nflud: 1\n");
  EXPECT_EQ(p.size(), 3u);
}

TEST(SceneLoader, ChoiceSuggestsAllowedValue) {
  const auto p = problems_of("fluid:\n  collision: regularised\n");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NE(p[0].message.find("did you mean 'regularized'"), std::string::npos) << p[0].message;
}

TEST(SceneLoader, MachNumberTooHighIsRefused) {
  // 30 m/s on dx = 1 mm, dt = 1e-5 s is 0.3 lattice units: Mach 0.52.
  const auto p = problems_of("initial_flow:\n  velocity_m_s: 30\n");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NE(p[0].message.find("Mach"), std::string::npos) << p[0].message;
}

TEST(SceneLoader, OverridesReachTheSceneAndAreBlamedOnTheCommandLine) {
  const Scene s =
      load_scene_text("name: x\n", "x.yaml", {parse_override("fluid.viscosity_m2_s=2e-6")});
  EXPECT_DOUBLE_EQ(s.simulation.fluid.viscosity_m2_s, 2e-6);
  const auto p = problems_of("name: x\n", {parse_override("fluid.viscosity_m2_s=-2")});
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].file, "--set fluid.viscosity_m2_s");
}

TEST(SceneLoader, MalformedOverrideIsRefused) {
  EXPECT_THROW(parse_override("fluid.viscosity_m2_s"), SceneError);
  EXPECT_THROW(parse_override(".fluid=1"), SceneError);
  EXPECT_THROW(parse_override("fluid.=1"), SceneError);
}

// Issue 12: an override value yaml-cpp cannot parse was an uncaught YAML::ParserException.
TEST(SceneLoader, OverrideValueThatIsNotYamlIsAProblemOfThatOption) {
  for (const char* value : {"[1", "{a: ", "*undefined_alias", "]"}) {
    const auto p =
        problems_of("name: x\n", {parse_override(std::string("fluid.viscosity_m2_s=") + value)});
    ASSERT_EQ(p.size(), 1u) << value;
    EXPECT_EQ(p[0].file, "--set fluid.viscosity_m2_s");
    EXPECT_NE(p[0].message.find("expected a YAML value"), std::string::npos) << p[0].message;
  }
  const auto vary = problems_of("name: x\n", {parse_override("pipe.length_m=[", "--vary")});
  ASSERT_EQ(vary.size(), 1u);
  EXPECT_EQ(vary[0].file, "--vary pipe.length_m");
}

TEST(SceneLoader, OverrideOfASceneThatIsNotAMappingReportsTheScene) {
  const auto p = problems_of("[1, 2]\n", {parse_override("fluid.viscosity_m2_s=1e-6")});
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NE(p[0].message.find("expected a mapping"), std::string::npos) << p[0].message;
}

TEST(SceneLoader, NameMustBeOneSafePathComponent) {
  for (const char* name : {"../../escape", "a/b", ".hidden", "", "a b", "x\\y"}) {
    const auto p = problems_of(std::string("name: '") + name + "'\n");
    ASSERT_EQ(p.size(), 1u) << name;
    EXPECT_EQ(p[0].key_path, "name");
    EXPECT_EQ(p[0].line, 1);
    EXPECT_EQ(p[0].column, 7);
    EXPECT_NE(p[0].message.find("expected one safe path component"), std::string::npos);
  }
  EXPECT_EQ(load_scene_text("name: study-d20mm-v1.5\n", "x.yaml").name, "study-d20mm-v1.5");
  // The default name comes from the file name, which must then follow the same rule.
  EXPECT_THROW(load_scene_text("", "my scene.yaml"), SceneError);
  EXPECT_EQ(load_scene_text("", "dir/my_scene.yaml").name, "my_scene");
}

TEST(SceneLoader, LatticeTooLargeToAllocateIsRefused) {
  const auto p = problems_of("lattice: {dx_m: 1.0e-6, dt_s: 1.0e-9}\n");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NE(p[0].message.find("lattice cells; at most"), std::string::npos) << p[0].message;
}

// output.frame_interval_s: left out, a frame at every sample; a whole multiple of
// output.interval_s (to round-off) is taken; anything else is refused at its own line and key.
TEST(SceneLoader, FrameIntervalDefaultsToTheOutputInterval) {
  const Scene s = load_scene_text("output:\n  interval_s: 0.005\n", "x.yaml");
  EXPECT_DOUBLE_EQ(s.output.frame_interval_s, 0.005);
  // An interval set on the command line carries the default with it (the study's quick cases).
  const Scene set =
      load_scene_text("name: x\n", "x.yaml", {parse_override("output.interval_s=0.01")});
  EXPECT_DOUBLE_EQ(set.output.frame_interval_s, 0.01);
}

TEST(SceneLoader, FrameIntervalTakesAWholeMultipleOfTheOutputInterval) {
  // 0.1 / 0.02 and 0.3 / 0.1 are 5 and 3 only to round-off (0.3 / 0.1 = 2.9999999999999996).
  for (const char* yaml : {"output: {interval_s: 0.02, frame_interval_s: 0.1}\n",
                           "output: {interval_s: 0.1, frame_interval_s: 0.3}\n",
                           "output: {interval_s: 0.02, frame_interval_s: 0.02}\n"}) {
    EXPECT_TRUE(problems_of(yaml).empty()) << yaml;
  }
  EXPECT_DOUBLE_EQ(load_scene_text("output: {interval_s: 0.02, frame_interval_s: 0.1}\n", "x.yaml")
                       .output.frame_interval_s,
                   0.1);
}

TEST(SceneLoader, FrameIntervalThatIsNoWholeMultipleIsRefusedWithItsKeyAndLine) {
  for (const char* frame : {"0.05", "0.01", "0.0201"}) {  // 2.5 times, half, 1.005 times
    const auto p = problems_of(
        std::string("name: x\noutput:\n  interval_s: 0.02\n  frame_interval_s: ") + frame + "\n");
    ASSERT_EQ(p.size(), 1u) << frame;
    EXPECT_EQ(p[0].key_path, "output.frame_interval_s");
    EXPECT_EQ(p[0].line, 4);
    EXPECT_NE(p[0].message.find("expected a whole multiple"), std::string::npos) << p[0].message;
    EXPECT_NE(p[0].message.find("output.interval_s = 0.02"), std::string::npos) << p[0].message;
    EXPECT_NE(p[0].format().find("test.yaml:4:"), std::string::npos) << p[0].format();
  }
  const auto set = problems_of("name: x\n", {parse_override("output.frame_interval_s=0.03")});
  ASSERT_EQ(set.size(), 1u);
  EXPECT_EQ(set[0].file, "--set output.frame_interval_s");
}

TEST(SceneLoader, ABadOutputIntervalIsReportedOnceNotAgainAsAFrameIntervalProblem) {
  const auto p = problems_of("output: {interval_s: -1, frame_interval_s: 0.05}\n");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].key_path, "output.interval_s");
  const auto frame = problems_of("output: {frame_interval_s: 0}\n");
  ASSERT_EQ(frame.size(), 1u);
  EXPECT_EQ(frame[0].key_path, "output.frame_interval_s");
  EXPECT_NE(frame[0].message.find("positive number (s)"), std::string::npos) << frame[0].message;
}

}  // namespace
}  // namespace pf::app
