// The 3D films' cross-section inset (issue 13) against a golden image (tolerance: golden.hpp),
// and a perturbation test: a frame that carries no cross-section must fail the comparison.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "golden.hpp"
#include "render/frame_renderer.hpp"
#include "render/image_compare.hpp"
#include "render/test_pattern.hpp"

namespace pf::render {
namespace {

using testing::expect_matches_golden;
using testing::golden_path;

RenderOptions with_inset() {
  RenderOptions o;
  o.width = 900;
  o.height = 180;
  o.cross_section_inset = true;
  return o;
}

// The test pattern without beads, and a 40 x 40 section of a 1/7 power law in the circle
// inscribed in it (NaN outside), as a pipe run's frame carries.
TestPattern pipe_frame() {
  TestPatternOptions o;
  o.particles = false;
  TestPattern pattern(o);
  FrameData& f = pattern.frame;
  constexpr int n = 40;
  f.cross_section_n = n;
  f.cross_section_x_m = 0.25;
  f.cross_section_m_s.assign(n * n, std::nan(""));
  for (int row = 0; row < n; ++row) {
    for (int column = 0; column < n; ++column) {
      const double r = std::hypot(row + 0.5 - n / 2.0, column + 0.5 - n / 2.0) / (n / 2.0);
      if (r < 1) f.cross_section_m_s[row * n + column] = 1.22 * std::pow(1 - r, 1 / 7.0);
    }
  }
  return pattern;
}

TEST(CrossSectionInset, MatchesGolden) {
  const TestPattern pattern = pipe_frame();
  expect_matches_golden(FrameRenderer(with_inset()).render(pattern.frame), "cross_section_900x180");
}

TEST(CrossSectionInsetPerturbed, FrameWithoutTheSectionFails) {
  TestPattern pattern = pipe_frame();
  pattern.frame.cross_section_n = 0;
  pattern.frame.cross_section_m_s.clear();
  const Image perturbed = FrameRenderer(with_inset()).render(pattern.frame);
  const auto golden = golden_path("cross_section_900x180");
  const Image expected = std::filesystem::exists(golden)
                             ? read_png(golden.string())
                             : FrameRenderer(with_inset()).render(pipe_frame().frame);
  const CompareResult r = compare_images(perturbed, expected);
  EXPECT_FALSE(r.match) << r.summary();
  std::printf("perturbed: %s\n", r.summary().c_str());
}

}  // namespace
}  // namespace pf::render
