// The fluid kernel's partially saturated cells (lbm::CoveredCells) in a dense bed's pattern
// (many short covered runs per row, the seam columns among them, rows with none) and in a
// sparse one (gaps of up to 40 columns, so that some runs are spans of their own and others
// share a span across a gap under the kernel's 16 columns), spans widened to the kernel's
// 8-column grid and one run on that grid, which the kernel reads and writes in its slots
// directly, for both streaming schemes, with forcing, LES and the regularized operator.
// - A covered cell of solid fraction 0 is plain fluid bit for bit, and gains no momentum.
// - Otherwise each covered cell holds the Noble & Torczynski (1998) blend
//   f' = (1 - B) f_fluid + B (f + Omega_s) of its own streamed populations (docs/method.md
//   section 5), computed here from the operator's collide_cell and the lattice-generic
//   imb::blend_solid_term: to round-off (1e-13 on populations of O(0.1): the test's
//   compilation may contract multiply-adds the kernel's does not), and every cell that is
//   not covered is bit for bit the plain kernel's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "engine/imb/solid_term.hpp"
#include "engine/lbm/collision.hpp"
#include "engine/lbm/fluid_solver.hpp"
#include "tests/engine/lbm/perturbed_state.hpp"

namespace pf::lbm {
namespace {

constexpr int kNx = 97, kNy = 9;
constexpr double kAx = 3e-6, kAy = -1e-6;
constexpr double kTau0 = 0.50003, kSmagorinsky = 0.14;
constexpr double kRoundOff = 1e-13;

FluidSolver perturbed_solver(StreamingScheme streaming) {
  CollisionParameters p;
  p.op = CollisionOperator::kRegularized;
  p.tau0 = kTau0;
  p.smagorinsky_constant = kSmagorinsky;
  FluidSolver solver(kNx, kNy, p, BoundaryY::kWalls, streaming);
  solver.set_body_acceleration(kAx, kAy);
  solver.restore_post_collision_populations(perturbed_equilibrium_state(kNx, kNy, 5));
  return solver;
}

// Runs of 1-7 cells with gaps of 1 to max_gap, from column 0 in some rows, to column nx - 1
// in others; row 4 has one run alone, columns 9-24, whose ends lie on the kernel's 8-column
// grid from column 1.
std::vector<std::uint32_t> covered_pattern(int max_gap, std::mt19937_64& rng) {
  std::vector<std::uint32_t> covered;
  std::uniform_int_distribution<int> run(1, 7), gap(1, max_gap);
  for (int y = 0; y < kNy; ++y) {
    if (y == 4) {
      for (int x = 9; x < 25; ++x) covered.push_back(static_cast<std::uint32_t>(y * kNx + x));
      continue;
    }
    for (int x = y % 2 == 0 ? 0 : gap(rng); x < kNx; x += gap(rng)) {
      for (const int end = std::min(kNx, x + run(rng)); x < end; ++x)
        covered.push_back(static_cast<std::uint32_t>(y * kNx + x));
    }
  }
  return covered;
}

void expect_zero_fraction_is_fluid(StreamingScheme streaming, int max_gap, int min_share) {
  FluidSolver plain = perturbed_solver(streaming);
  FluidSolver covering = perturbed_solver(streaming);
  std::mt19937_64 rng(11);
  const std::vector<std::uint32_t> covered = covered_pattern(max_gap, rng);
  ASSERT_GT(covered.size(), plain.cells() / min_share);
  covering.set_covered_cells(covered);
  // A solid velocity that would matter at any fraction above 0.
  for (std::size_t k = 0; k < covered.size(); ++k) {
    covering.covered().solid_velocity_x()[k] = 0.03;
    covering.covered().solid_velocity_y()[k] = -0.02;
  }
  for (int step = 0; step < 3; ++step) {
    plain.step();
    covering.stream_collide();
    for (std::size_t k = 0; k < covered.size(); ++k) {
      ASSERT_EQ(covering.covered().gained_x()[k], 0.0) << "cell " << covered[k];
      ASSERT_EQ(covering.covered().gained_y()[k], 0.0) << "cell " << covered[k];
    }
    covering.finish_step();
    ASSERT_EQ(plain.post_collision_populations(), covering.post_collision_populations()) << "step " << step;
  }
}

void expect_noble_torczynski_blend(StreamingScheme streaming, SolidWeighting weighting, int max_gap) {
  FluidSolver covering = perturbed_solver(streaming);
  std::mt19937_64 rng(17);
  const std::vector<std::uint32_t> covered = covered_pattern(max_gap, rng);
  covering.set_covered_cells(covered);
  CoveredCells& cc = covering.covered();
  cc.set_weighting(weighting);
  std::uniform_real_distribution<double> fraction(0.0, 1.0), velocity(-0.04, 0.04);
  for (std::size_t k = 0; k < covered.size(); ++k) {
    cc.solid_fraction()[k] = k % 5 == 0 ? 1.0 : fraction(rng);  // every fifth fully covered
    cc.solid_velocity_x()[k] = velocity(rng);
    cc.solid_velocity_y()[k] = velocity(rng);
  }
  const std::size_t cells = covering.cells();
  for (int step = 0; step < 3; ++step) {
    // The same state without covered cells: what every other cell must be.
    FluidSolver plain = covering;
    plain.set_covered_cells({});
    std::vector<double> streamed(kQ * covered.size());
    for (std::size_t k = 0; k < covered.size(); ++k) {
      double f[kQ];
      covering.streamed_populations(static_cast<int>(covered[k] % kNx), static_cast<int>(covered[k] / kNx), f);
      for (int i = 0; i < kQ; ++i) streamed[i * covered.size() + k] = f[i];
    }
    plain.step();
    covering.stream_collide();
    std::vector<double> expected = plain.post_collision_populations();
    for (std::size_t k = 0; k < covered.size(); ++k) {
      double f[kQ], collided[kQ];
      for (int i = 0; i < kQ; ++i) collided[i] = f[i] = streamed[i * covered.size() + k];
      const CollidedCell fluid = collide_cell<CollisionOperator::kRegularized, true, true>(
          collided, RowRelaxation{kTau0, 1.0 / kTau0}, 18.0 * kSmagorinsky * kSmagorinsky, kAx, kAy);
      const double eps = cc.solid_fraction()[k];
      const double weight = eps < 1.0 ? solid_weight(weighting, eps, fluid.tau) : 1.0;
      const Vector<2> gained = imb::blend_solid_term<D2Q9>(collided, f, fluid.rho, {fluid.ux, fluid.uy},
                                                          {cc.solid_velocity_x()[k], cc.solid_velocity_y()[k]},
                                                          weight);
      EXPECT_NEAR(cc.gained_x()[k], gained[0], kRoundOff) << "step " << step << " cell " << covered[k];
      EXPECT_NEAR(cc.gained_y()[k], gained[1], kRoundOff) << "step " << step << " cell " << covered[k];
      for (int i = 0; i < kQ; ++i) expected[i * cells + covered[k]] = collided[i];
    }
    covering.finish_step();
    const std::vector<double> got = covering.post_collision_populations();
    std::vector<char> is_covered(cells, 0);
    for (std::uint32_t c : covered) is_covered[c] = 1;
    for (std::size_t slot = 0; slot < got.size(); ++slot) {
      if (is_covered[slot % cells]) {
        ASSERT_NEAR(got[slot], expected[slot], kRoundOff) << "step " << step << " slot " << slot;
      } else {
        ASSERT_EQ(got[slot], expected[slot]) << "step " << step << " slot " << slot;
      }
    }
  }
}

TEST(CoveredCells, ZeroFractionIsFluidBitForBitDenseAa) { expect_zero_fraction_is_fluid(StreamingScheme::kAa, 5, 3); }
TEST(CoveredCells, ZeroFractionIsFluidBitForBitDensePull) {
  expect_zero_fraction_is_fluid(StreamingScheme::kPull, 5, 3);
}
TEST(CoveredCells, ZeroFractionIsFluidBitForBitSparseAa) {
  expect_zero_fraction_is_fluid(StreamingScheme::kAa, 40, 12);
}
TEST(CoveredCells, BlendIsNobleTorczynskiDenseAa) {
  expect_noble_torczynski_blend(StreamingScheme::kAa, SolidWeighting::kNobleTorczynski, 5);
}
TEST(CoveredCells, BlendIsNobleTorczynskiDensePull) {
  expect_noble_torczynski_blend(StreamingScheme::kPull, SolidWeighting::kNobleTorczynski, 5);
}
TEST(CoveredCells, BlendIsNobleTorczynskiSparseAa) {
  expect_noble_torczynski_blend(StreamingScheme::kAa, SolidWeighting::kNobleTorczynski, 40);
}
TEST(CoveredCells, BlendWithSolidFractionWeightSparsePull) {
  expect_noble_torczynski_blend(StreamingScheme::kPull, SolidWeighting::kSolidFraction, 40);
}

}  // namespace
}  // namespace pf::lbm
