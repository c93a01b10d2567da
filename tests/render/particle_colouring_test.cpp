// Particle colourings for beds of hundreds (issue 16): the colours by saltation state, size and
// velocity, their keys, and snapshot tests against golden images (tolerance: golden.hpp) with
// a perturbation test showing that a wrong particle map fails the comparison.
#include <gtest/gtest.h>

#include <cstdio>

#include "golden.hpp"
#include "render/colour_map.hpp"
#include "render/frame_renderer.hpp"
#include "render/image_compare.hpp"
#include "render/particle_colouring.hpp"
#include "render/test_pattern.hpp"

namespace pf::render {
namespace {

using testing::expect_matches_golden;
using testing::golden_path;

void expect_same(const Rgb& a, const Rgb& b) {
  for (int c = 0; c < 3; ++c) EXPECT_DOUBLE_EQ(a[c], b[c]) << "channel " << c;
}

// The test pattern's five beads with diameters 6, 8, 10, 12 and 14 mm and vx = 0, 0.5, ... 2 m/s;
// the last one saltating now.
TestPattern graded_beads() {
  TestPattern pattern;
  for (std::size_t k = 0; k < pattern.frame.particles.size(); ++k) {
    pattern.frame.particles[k].radius_m = 0.003 + 0.001 * k;
    pattern.frame.particles[k].vx_m_s = 0.5 * k;
  }
  pattern.frame.particles.back().saltating_now = true;
  return pattern;
}

TEST(ParticleColours, SizeSpansTheMapFromTheSmallestToTheLargestBead) {
  const TestPattern pattern = graded_beads();
  ParticleColours colours(ParticleColouring::kSize, "viridis");
  colours.prepare(pattern.frame, 1.25);
  const auto& beads = pattern.frame.particles;
  expect_same(colours.colour(beads.front()), sample_colour_map("viridis", 0.0));
  expect_same(colours.colour(beads[2]), sample_colour_map("viridis", 0.5));
  expect_same(colours.colour(beads.back()), sample_colour_map("viridis", 1.0));
  ASSERT_TRUE(colours.key().has_value());
  EXPECT_EQ(colours.key()->title, "bead d (mm)");
  EXPECT_DOUBLE_EQ(colours.key()->lo, 6.0);
  EXPECT_DOUBLE_EQ(colours.key()->hi, 14.0);
}

TEST(ParticleColours, VelocityReadsOnTheBandsScaleAndClampsAboveIt) {
  const TestPattern pattern = graded_beads();
  ParticleColours colours(ParticleColouring::kVelocity, "coolwarm");
  colours.prepare(pattern.frame, 1.0);  // bands up to 1 m/s
  const auto& beads = pattern.frame.particles;
  expect_same(colours.colour(beads[0]), sample_colour_map("coolwarm", 0.0));
  expect_same(colours.colour(beads[1]), sample_colour_map("coolwarm", 0.5));
  expect_same(colours.colour(beads[4]), sample_colour_map("coolwarm", 1.0));  // 2 m/s
  EXPECT_EQ(colours.key()->title, "bead vx (m/s)");
  EXPECT_DOUBLE_EQ(colours.key()->hi, 1.0);
}

TEST(ParticleColours, SaltationStateIsBedSaltatingOrLanded) {
  ParticleGlyph bead;
  const ParticleColours colours(ParticleColouring::kSaltationState, "viridis");
  const Rgb in_bed = colours.colour(bead);
  bead.saltation_order = 7;
  bead.saltating_now = true;
  const Rgb saltating = colours.colour(bead);
  bead.saltating_now = false;
  const Rgb landed = colours.colour(bead);
  EXPECT_NE(in_bed, saltating);
  EXPECT_NE(in_bed, landed);
  EXPECT_NE(saltating, landed);
  expect_same(in_bed, {0, 0, 0});
  EXPECT_FALSE(colours.key().has_value());
}

TEST(ParticleColours, SaltationOrderIsTheStudysColours) {
  ParticleGlyph bead;
  bead.saltation_order = 3;
  EXPECT_EQ(ParticleColours(ParticleColouring::kSaltationOrder, "viridis").colour(bead),
            saltation_colour(3));
}

TEST(ParticleColours, UnknownMapIsRefused) {
  EXPECT_THROW(ParticleColours(ParticleColouring::kSize, "sepia"), std::invalid_argument);
}

RenderOptions coloured_by(ParticleColouring colouring) {
  RenderOptions o;
  o.width = 900;
  o.height = 180;
  o.particle_colouring = colouring;
  return o;
}

Image draw(const RenderOptions& options) {
  const TestPattern pattern = graded_beads();
  return FrameRenderer(options).render(pattern.frame);
}

void expect_detected(const Image& perturbed, const std::string& golden) {
  const Image expected = std::filesystem::exists(golden_path(golden))
                             ? read_png(golden_path(golden).string())
                             : draw(coloured_by(ParticleColouring::kSize));
  const CompareResult r = compare_images(perturbed, expected);
  EXPECT_FALSE(r.match) << r.summary();
  std::printf("perturbed: %s\n", r.summary().c_str());
}

TEST(ParticleColourSnapshot, SizeWithItsKeyMatchesGolden) {
  expect_matches_golden(draw(coloured_by(ParticleColouring::kSize)), "particle_size_900x180");
}

TEST(ParticleColourSnapshot, SaltationStateMatchesGolden) {
  expect_matches_golden(draw(coloured_by(ParticleColouring::kSaltationState)),
                        "particle_state_900x180");
}

TEST(ParticleColourPerturbed, WrongParticleMapFails) {
  RenderOptions o = coloured_by(ParticleColouring::kSize);
  o.particle_colour_map = "grey";
  expect_detected(draw(o), "particle_size_900x180");
}

}  // namespace
}  // namespace pf::render
