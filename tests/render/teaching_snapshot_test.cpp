// Snapshot tests of the teaching overlays (issue 15) — live plots, profile inset, labels and the
// teaching preset — against golden images in assets/golden/, and the perturbation tests proving
// that each comparison fails when an element is missing or a bead's curve has the wrong colour.
// Tolerance and how to regenerate: see golden.hpp (0.1 % of the pixels beyond 32/255).
#include <gtest/gtest.h>

#include <cstdio>
#include <functional>

#include "golden.hpp"
#include "render/comparison_layout.hpp"
#include "render/frame_labels.hpp"
#include "render/frame_renderer.hpp"
#include "render/image_compare.hpp"
#include "render/plot_history.hpp"
#include "render/test_pattern.hpp"

namespace pf::render {
namespace {

using testing::expect_matches_golden;
using testing::golden_path;

RenderOptions small_frame() {
  RenderOptions o;
  o.width = 900;
  o.height = 180;
  o.plot_height = 220;
  o.plot_time_max_s = 0.5;
  return o;
}

RenderOptions live_plots_only() {
  RenderOptions o = small_frame();
  o.plot_bead_velocity = o.plot_bulk_velocity = o.plot_lift = true;
  return o;
}

RenderOptions profile_only() {
  RenderOptions o = small_frame();
  o.profile_inset = true;
  o.profile_x_m = 0.06;  // through the vortex at 0.4 s, so that u(y) departs from the power law
  return o;
}

RenderOptions labels_only() {
  RenderOptions o = small_frame();
  o.bead_numbers = o.saltation_markers = o.scale_bar = o.time_label = true;
  return o;
}

RenderOptions teaching() {
  RenderOptions o = teaching_preset(small_frame());
  o.trail_seconds = 0;  // trails have their own golden (snapshot_test.cpp)
  return o;
}

// The last of 11 frames, t = 0 ... 0.4 s, of the pattern whose beads accelerate and saltate in
// time (beads 1-4 saltate at 0.05 k s); `perturb` may change each frame before it is drawn.
Image film_end(const RenderOptions& options,
               const std::function<void(FrameData&)>& perturb = {}) {
  FrameRenderer renderer(options);
  Image last;
  for (int n = 0; n <= 10; ++n) {
    TestPatternOptions o;
    o.time_s = 0.04 * n;
    o.beads_in_time = true;
    TestPattern pattern(o);
    if (perturb) perturb(pattern.frame);
    last = renderer.render(pattern.frame);
  }
  return last;
}

Image rows(const Image& image, int y0, int height) {
  Image out(image.width, height);
  for (int y = 0; y < height; ++y)
    std::copy_n(image.pixel(0, y0 + y), std::size_t(image.width) * 3, out.pixel(0, y));
  return out;
}

// The golden when present, else this build's own rendering (as in snapshot_test.cpp).
Image reference(const std::string& name, const RenderOptions& options) {
  const auto path = golden_path(name);
  return std::filesystem::exists(path) ? read_png(path.string()) : film_end(options);
}

void expect_detected(const Image& perturbed, const Image& reference_image) {
  const CompareResult r = compare_images(perturbed, reference_image);
  EXPECT_FALSE(r.match) << r.summary();
  std::printf("perturbed: %s\n", r.summary().c_str());  // the margin over the tolerance
}

TEST(TeachingSnapshot, LivePlotsMatchGolden) {
  const Image img = film_end(live_plots_only());
  EXPECT_EQ(img.width, 900);
  EXPECT_EQ(img.height, 180 + 220);
  expect_matches_golden(img, "live_plots_900x400");
}

TEST(TeachingSnapshot, ProfileInsetMatchesGolden) {
  expect_matches_golden(film_end(profile_only()), "profile_inset_900x400");
}

TEST(TeachingSnapshot, LabelsMatchGolden) {
  const Image img = film_end(labels_only());
  EXPECT_EQ(img.height, 180);  // labels alone add no plot strip
  expect_matches_golden(img, "labels_900x180");
}

TEST(TeachingSnapshot, TeachingPresetMatchesGolden) {
  expect_matches_golden(film_end(teaching()), "teaching_900x400");
}

TEST(TeachingPerturbed, MissingBulkVelocityCurveFails) {
  RenderOptions o = live_plots_only();
  o.plot_bulk_velocity = false;
  expect_detected(film_end(o), reference("live_plots_900x400", live_plots_only()));
}

TEST(TeachingPerturbed, MissingLiftPlotFails) {
  RenderOptions o = live_plots_only();
  o.plot_lift = false;
  expect_detected(film_end(o), reference("live_plots_900x400", live_plots_only()));
}

// Only the plot strip is compared, so that it is the curve's colour that fails, not the disk's:
// bead 2's curve (yellow, saltation order 2) drawn in the colour of order 3 (green).
TEST(TeachingPerturbed, WrongBeadColourOnItsCurveFails) {
  const RenderOptions o = live_plots_only();
  const Image good = reference("live_plots_900x400", o);
  const Image wrong = film_end(o, [](FrameData& f) {
    if (f.particles[2].saltation_order == 2) f.particles[2].saltation_order = 3;
  });
  const CompareResult same = compare_images(rows(film_end(o), 180, 220), rows(good, 180, 220));
  EXPECT_TRUE(same.match) << same.summary();
  expect_detected(rows(wrong, 180, 220), rows(good, 180, 220));
}

TEST(TeachingPerturbed, MissingSaltationMarkersFail) {
  RenderOptions o = teaching();
  o.saltation_markers = false;
  expect_detected(film_end(o), reference("teaching_900x400", teaching()));
}

TEST(TeachingPerturbed, MissingReferenceProfileFails) {
  expect_detected(film_end(profile_only(), [](FrameData& f) { f.reference_profile_m_s.clear(); }),
                  reference("profile_inset_900x400", profile_only()));
}

TEST(TeachingPerturbed, MissingBeadNumbersFail) {
  RenderOptions o = labels_only();
  o.bead_numbers = false;
  expect_detected(film_end(o), reference("labels_900x180", labels_only()));
}

TEST(TeachingPerturbed, MissingScaleBarFails) {
  RenderOptions o = labels_only();
  o.scale_bar = false;
  expect_detected(film_end(o), reference("labels_900x180", labels_only()));
}

TEST(TeachingPerturbed, MissingTimeLabelFails) {
  RenderOptions o = labels_only();
  o.time_label = false;
  expect_detected(film_end(o), reference("labels_900x180", labels_only()));
}

// A comparison-film frame (pipeflow film): two runs stacked, each under its label strip.
Image comparison_frame(const std::vector<std::string>& labels) {
  RenderOptions o;
  o.width = 450;
  o.height = 90;
  FrameRenderer renderer(o);
  std::vector<Image> panels;
  for (double v : {1.0, 3.0}) {
    TestPatternOptions p;
    p.flow_velocity_m_s = v;
    panels.push_back(renderer.render(TestPattern(p).frame));
  }
  ComparisonLayout layout(labels);
  const Image img = layout.compose(panels);
  EXPECT_EQ(layout.panel_top(0), 30);
  EXPECT_EQ(layout.panel_top(1), 30 + 90 + 6 + 30);
  return img;
}

TEST(TeachingSnapshot, ComparisonFrameMatchesGolden) {
  const Image img = comparison_frame({"V = 1 m/s", "V = 3 m/s"});
  EXPECT_EQ(img.height, 2 * (30 + 90) + 6);
  expect_matches_golden(img, "comparison_450x246");
}

TEST(TeachingPerturbed, MissingComparisonLabelFails) {
  const auto path = golden_path("comparison_450x246");
  const Image good = std::filesystem::exists(path) ? read_png(path.string())
                                                   : comparison_frame({"V = 1 m/s", "V = 3 m/s"});
  expect_detected(comparison_frame({"V = 1 m/s", ""}), good);
}

TEST(PlotHistory, RecordsEachFrameAndStartsOverWhenTimeGoesBack) {
  PlotHistory h;
  for (double t : {0.0, 0.1, 0.2}) {
    TestPatternOptions o;
    o.time_s = t;
    o.beads_in_time = true;
    h.record(TestPattern(o).frame);
  }
  ASSERT_EQ(h.beads().size(), 5u);
  EXPECT_EQ(h.beads().at(3).t_s.size(), 3u);
  EXPECT_EQ(h.bulk_t_s().size(), 3u);
  EXPECT_EQ(h.beads().at(3).saltation_order, 3);  // saltated at 0.15 s
  EXPECT_DOUBLE_EQ(h.beads().at(3).first_saltation_time_s, 0.15);
  // Linear interpolation between the frames at 0.1 and 0.2 s (exact for a straight segment).
  const auto& b = h.beads().at(3);
  EXPECT_DOUBLE_EQ(PlotHistory::vx_at(b, 0.15), 0.5 * (b.vx_m_s[1] + b.vx_m_s[2]));
  TestPatternOptions earlier;
  earlier.time_s = 0.05;
  h.record(TestPattern(earlier).frame);
  EXPECT_EQ(h.beads().at(3).t_s.size(), 1u);
}

TEST(FrameLabels, ScaleBarIsOneTwoOrFiveTimesAPowerOfTen) {
  EXPECT_DOUBLE_EQ(FrameLabels::scale_bar_mm(0.5), 50);   // 62.5 mm allowed
  EXPECT_DOUBLE_EQ(FrameLabels::scale_bar_mm(1.0), 100);  // 125 mm allowed
  EXPECT_DOUBLE_EQ(FrameLabels::scale_bar_mm(0.1), 10);   // 12.5 mm allowed
  EXPECT_DOUBLE_EQ(FrameLabels::scale_bar_mm(0.15), 10);  // 18.75 mm allowed
  EXPECT_DOUBLE_EQ(FrameLabels::scale_bar_mm(0.2), 20);   // 25 mm allowed
}

}  // namespace
}  // namespace pf::render
