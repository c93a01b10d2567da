// Tests of FrameRenderer: no display needed, layout, particle colours, periodic images, options.
#include "render/frame_renderer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "render/colour_map.hpp"
#include "render/test_pattern.hpp"

namespace pf::render {
namespace {

std::array<int, 3> colour_at(const Image& img, std::array<double, 2> p) {
  const std::uint8_t* c = img.pixel(int(std::lround(p[0])), int(std::lround(p[1])));
  return {c[0], c[1], c[2]};
}

std::array<int, 3> bytes(const Rgb& c) {
  return {int(std::lround(255 * c[0])), int(std::lround(255 * c[1])), int(std::lround(255 * c[2]))};
}

TEST(FrameRenderer, RendersWithoutDisplayAtRequestedSize) {
  unsetenv("DISPLAY");
  TestPattern pattern;
  FrameRenderer renderer;
  const Image img = renderer.render(pattern.frame);
  ASSERT_EQ(img.width, 1500);
  ASSERT_EQ(img.height, 300);
  ASSERT_EQ(img.rgb.size(), 1500u * 300 * 3);
  long non_white = 0;  // a black frame or an empty one means the GL setup failed
  for (std::size_t n = 0; n < img.rgb.size(); n += 3) non_white += img.rgb[n] + img.rgb[n + 1] + img.rgb[n + 2] < 700;
  EXPECT_GT(non_white, 1500 * 200);
}

TEST(FrameRenderer, DisksHaveTheirSaltationColour) {
  TestPattern pattern;
  FrameRenderer renderer;
  const Image img = renderer.render(pattern.frame);
  for (const ParticleGlyph& p : pattern.frame.particles) {
    EXPECT_EQ(colour_at(img, renderer.to_pixel(p.x_m, p.y_m)), bytes(saltation_colour(p.saltation_order)))
        << "particle " << p.id;
  }
}

TEST(FrameRenderer, DiskCrossingTheSeamAppearsOnBothSides) {
  TestPattern pattern;
  FrameRenderer renderer;
  const ParticleGlyph& p = pattern.frame.particles.back();  // centre 5 mm left of x = L
  ASSERT_GT(p.x_m + p.radius_m, pattern.frame.length_m());
  const Image img = renderer.render(pattern.frame);
  const auto expected = bytes(saltation_colour(p.saltation_order));
  EXPECT_EQ(colour_at(img, renderer.to_pixel(p.x_m - p.radius_m / 2, p.y_m)), expected);
  EXPECT_EQ(colour_at(img, renderer.to_pixel(0.002, p.y_m)), expected);  // the periodic image
}

// A 3D mid-plane frame projects spheres from in front of and behind the plane: where two
// overlap, the nearer one (larger z_m, towards the viewer) is the one seen, in either list order.
TEST(FrameRenderer, NearerSphereCoversTheFartherOne) {
  TestPattern pattern;
  ASSERT_GE(pattern.frame.particles.size(), 2u);
  ParticleGlyph back = pattern.frame.particles[0], front = back;
  back.saltation_order = 1;
  back.z_m = -0.02;
  front.saltation_order = 2;
  front.z_m = 0.01;
  front.x_m = back.x_m + back.radius_m;  // their overlap is the lens between the two centres
  const double inside_both = back.x_m + 0.6 * back.radius_m;
  for (const bool front_first : {true, false}) {
    FrameData frame = pattern.frame;
    frame.particles = front_first ? std::vector{front, back} : std::vector{back, front};
    FrameRenderer renderer;
    const Image img = renderer.render(frame);
    EXPECT_EQ(colour_at(img, renderer.to_pixel(inside_both, back.y_m)), bytes(saltation_colour(2)))
        << (front_first ? "front listed first" : "back listed first");
    EXPECT_EQ(colour_at(img, renderer.to_pixel(back.x_m - 0.5 * back.radius_m, back.y_m)),
              bytes(saltation_colour(1)));
  }
}

TEST(FrameRenderer, FixedRangeFollowsFlowVelocityUnlessGiven) {
  TestPattern pattern;
  FrameRenderer by_flow;
  EXPECT_DOUBLE_EQ(by_flow.velocity_range(pattern.frame).second, 1.25);
  RenderOptions fixed;
  fixed.velocity_max_m_s = 3.3;
  EXPECT_DOUBLE_EQ(FrameRenderer(fixed).velocity_range(pattern.frame).second, 3.3);
  RenderOptions automatic;
  automatic.auto_range = true;
  const auto [lo, hi] = FrameRenderer(automatic).velocity_range(pattern.frame);
  EXPECT_GT(hi, 1.1);
  EXPECT_LT(lo, hi);
}

TEST(FrameRenderer, RejectsInconsistentFrames) {
  TestPattern pattern;
  FrameData bad = pattern.frame;
  bad.uy_m_s = bad.uy_m_s.subspan(1);
  FrameRenderer renderer;
  EXPECT_THROW(renderer.render(bad), std::invalid_argument);
  RenderOptions unknown;
  unknown.colour_map = "no-such-map";
  EXPECT_THROW(FrameRenderer{unknown}, std::invalid_argument);
}

TEST(FrameRenderer, SeveralRenderersAndSizesInOneProcess) {
  RenderOptions small;
  small.width = 301;
  small.height = 77;
  FrameRenderer a, b(small);
  TestPatternOptions coarse;
  coarse.nx = 100;
  coarse.ny = 20;
  coarse.dx_m = 5e-3;
  TestPattern fine_pattern, coarse_pattern(coarse);
  const Image ia = a.render(fine_pattern.frame);
  const Image ib = b.render(coarse_pattern.frame);
  const Image ia2 = a.render(coarse_pattern.frame);  // grid change reuses the renderer
  EXPECT_EQ(ib.width, 301);
  EXPECT_EQ(ib.height, 77);
  EXPECT_EQ(ia2.width, 1500);
  const auto& p = coarse_pattern.frame.particles[1];
  EXPECT_EQ(colour_at(ia2, a.to_pixel(p.x_m, p.y_m)), bytes(saltation_colour(1)));
}

}  // namespace
}  // namespace pf::render
