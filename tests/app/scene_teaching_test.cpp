// The teaching overlays' scene keys (issue 15): off by default, the `teaching` preset switches
// them on, keys beside the preset win, bad values are refused, and the echo reads back the same.
#include <gtest/gtest.h>

#include "app/scene_error.hpp"
#include "app/scene_json.hpp"
#include "app/scene_loader.hpp"

namespace pf::app {
namespace {

TEST(SceneTeaching, OverlaysAreOffByDefault) {
  const render::RenderOptions& v = load_scene_text("name: x\n", "x.yaml").output.render;
  EXPECT_FALSE(v.any_plot());
  EXPECT_FALSE(v.bead_numbers || v.saltation_markers || v.scale_bar || v.time_label);
  EXPECT_EQ(v.frame_height(), v.height);
}

TEST(SceneTeaching, PresetSwitchesTheOverlaysOnAndKeysBesideItWin) {
  const Scene s = load_scene_text(
      "name: x\nrun: {duration_s: 0.4}\noutput: {preset: teaching, plot_lift: false}\n", "x.yaml");
  const render::RenderOptions& v = s.output.render;
  EXPECT_TRUE(v.plot_bead_velocity && v.plot_bulk_velocity && v.profile_inset);
  EXPECT_FALSE(v.plot_lift);
  EXPECT_TRUE(v.bead_numbers && v.saltation_markers && v.scale_bar && v.time_label);
  EXPECT_DOUBLE_EQ(v.trail_seconds, 0.05);
  EXPECT_DOUBLE_EQ(v.plot_time_max_s, 0.4);  // the plots' time axis spans the run
  EXPECT_EQ(v.frame_height(), v.height + v.plot_height);
  const nlohmann::json echo = scene_to_json(s);
  EXPECT_EQ(scene_to_json(load_scene_text(echo.dump(), "echo")), echo);
}

TEST(SceneTeaching, ProfilePositionRoundTripsAndIsChecked) {
  const Scene s = load_scene_text("name: x\noutput: {profile_inset: true, profile_x_m: 0.2}\n", "x.yaml");
  EXPECT_DOUBLE_EQ(s.output.render.profile_x_m, 0.2);
  EXPECT_EQ(scene_to_json(load_scene_text(scene_to_json(s).dump(), "echo")), scene_to_json(s));
  try {
    load_scene_text("name: x\noutput: {profile_x_m: 7}\n", "x.yaml");  // the pipe is 0.5 m
    FAIL() << "expected a SceneError";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("profile_x_m"), std::string::npos) << e.what();
  }
}

TEST(SceneTeaching, UnknownPresetAndTooSmallPlotAreRefused) {
  for (const char* yaml : {"output: {preset: lecture}\n", "output: {plot_height: 10}\n"}) {
    EXPECT_THROW(load_scene_text(yaml, "x.yaml"), SceneError) << yaml;
  }
}

}  // namespace
}  // namespace pf::app
