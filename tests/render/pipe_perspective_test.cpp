// The perspective strip of a 3D run (render/pipe_perspective.hpp,
// RenderOptions::perspective_view): it adds perspective_height rows under the
// picture and leaves the picture itself as it was; the spheres show in it in
// their colours, left to right along the pipe as on the mid-plane; a 2D frame
// leaves it blank.
#include <gtest/gtest.h>

#include <cstdlib>

#include "render/frame_renderer.hpp"
#include "render/image.hpp"
#include "render/test_pattern.hpp"

namespace pf::render {
namespace {

// A 3D-like test pattern: the pattern's field as the mid-plane of a 0.1 m pipe, with its five
// beads (saltation orders 0-4: black, red, yellow, green, magenta) spread across the pipe.
TestPattern pipe_pattern() {
  TestPattern pattern;
  pattern.frame.pipe_diameter_m = 0.1;
  const double offsets[] = {0.0, 0.03, -0.03, 0.015, -0.015};
  for (std::size_t k = 0; k < pattern.frame.particles.size(); ++k)
    pattern.frame.particles[k].z_m = offsets[k];
  return pattern;
}

bool is_red(const std::uint8_t* c) { return c[0] > 140 && c[1] < 70 && c[2] < 70; }
bool is_green(const std::uint8_t* c) { return c[1] > 100 && c[0] < 80 && c[2] < 80; }

// Columns of the strip rows [top, bottom) holding pixels that `match`: their mean, or -1.
template <class Match>
double mean_column(const Image& image, int top, int bottom, Match&& match, long& count) {
  double sum = 0;
  count = 0;
  for (int y = top; y < bottom; ++y)
    for (int x = 0; x < image.width; ++x)
      if (match(image.pixel(x, y))) {
        sum += x;
        ++count;
      }
  return count ? sum / count : -1;
}

TEST(PipePerspective, AddsAStripUnderThePictureAndLeavesThePictureAlone) {
  unsetenv("DISPLAY");
  const TestPattern pattern = pipe_pattern();
  RenderOptions plain;
  RenderOptions with = plain;
  with.perspective_view = true;
  with.perspective_height = 200;
  FrameRenderer without_strip(plain), with_strip(with);
  const Image a = without_strip.render(pattern.frame);
  const Image b = with_strip.render(pattern.frame);
  ASSERT_EQ(b.width, a.width);
  ASSERT_EQ(b.height, a.height + 200);
  long differing = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      for (int c = 0; c < 3; ++c) differing += std::abs(a.pixel(x, y)[c] - b.pixel(x, y)[c]) > 32;
  EXPECT_EQ(differing, 0);
}

TEST(PipePerspective, ShowsTheSpheresInTheirColoursInPipeOrder) {
  const TestPattern pattern = pipe_pattern();
  RenderOptions with;
  with.perspective_view = true;
  FrameRenderer renderer(with);
  const Image image = renderer.render(pattern.frame);
  const int top = with.height, bottom = with.height + with.perspective_height;
  long red = 0, green = 0;
  // Bead 1 (red) is at x = 0.20 m and bead 3 (green) at 0.38 m of the 0.5 m pipe.
  const double red_x = mean_column(image, top, bottom, is_red, red);
  const double green_x = mean_column(image, top, bottom, is_green, green);
  // A 16 mm sphere seen across a 0.5 m pipe in a 1500-pixel strip covers some 40 x 40 pixels;
  // with shading at least a hundred of them keep the hue.
  EXPECT_GT(red, 100);
  EXPECT_GT(green, 100);
  EXPECT_LT(red_x, green_x);
  EXPECT_NEAR(red_x / image.width, 0.2 / 0.5 * 0.9, 0.12);  // the pipe spans ~90% of the width
  EXPECT_NEAR(green_x / image.width, 0.38 / 0.5 * 0.9, 0.12);
}

TEST(PipePerspective, IsBlankForAChannelFrame) {
  TestPattern pattern;  // pipe_diameter_m = 0: a 2D channel
  RenderOptions with;
  with.perspective_view = true;
  FrameRenderer renderer(with);
  const Image image = renderer.render(pattern.frame);
  long red = 0;
  mean_column(image, with.height, with.height + with.perspective_height, is_red, red);
  EXPECT_EQ(red, 0);
}

}  // namespace
}  // namespace pf::render
