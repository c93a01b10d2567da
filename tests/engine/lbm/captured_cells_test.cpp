// Captured cells in a dense bed's pattern (many short covered runs per row, the seam columns
// among them, rows with none) and in a sparse one (gaps of up to 40 columns, so that some runs
// are capture spans of their own, written straight into their slots, and others share a span
// across a gap under the kernel's 16 columns): the kernel hands out the captured cells' state
// from the spans it collides them in. Capturing must change no collided bit, and what it hands out
// must be exactly the state the cell collided from (streamed populations, moments, slots of the
// collided populations), for both streaming schemes and with forcing, LES and the regularized
// operator. Exact equality: the same arithmetic on the same inputs.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "engine/lbm/collision.hpp"
#include "engine/lbm/fluid_solver.hpp"

namespace pf::lbm {
namespace {

// max_gap: the widest gap between runs; min_share: captured cells are at least 1/min_share of all.
void expect_capture_is_exact(StreamingScheme streaming, int steps, int max_gap, int min_share) {
  const int nx = 97, ny = 9;
  const double ax = 3e-6, ay = -1e-6;
  CollisionParameters p;
  p.op = CollisionOperator::kRegularized;
  p.tau0 = 0.50003;
  p.smagorinsky_constant = 0.14;
  FluidSolver plain(nx, ny, p, BoundaryY::kWalls, streaming);
  FluidSolver capturing(nx, ny, p, BoundaryY::kWalls, streaming);
  plain.set_body_acceleration(ax, ay);
  capturing.set_body_acceleration(ax, ay);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-0.05, 0.05), noise(-2e-3, 2e-3);
  const std::size_t cells = static_cast<std::size_t>(nx) * ny;
  std::vector<double> state(kQ * cells);
  for (std::size_t c = 0; c < cells; ++c) {
    const double rho = 1.0 + u(rng), ux = u(rng), uy = u(rng);
    for (int i = 0; i < kQ; ++i) state[i * cells + c] = equilibrium(i, rho, ux, uy) + kWeight[i] * noise(rng);
  }
  plain.restore_post_collision_populations(state);
  capturing.restore_post_collision_populations(state);
  // Runs of 1-7 cells with gaps of 1 to max_gap, from column 0 in some rows, to column nx - 1
  // in others; row 4 has none.
  std::vector<std::uint32_t> captured;
  std::uniform_int_distribution<int> run(1, 7), gap(1, max_gap);
  for (int y = 0; y < ny; ++y) {
    if (y == 4) continue;
    for (int x = y % 2 == 0 ? 0 : gap(rng); x < nx; x += gap(rng)) {
      for (const int end = std::min(nx, x + run(rng)); x < end; ++x)
        captured.push_back(static_cast<std::uint32_t>(y * nx + x));
    }
  }
  ASSERT_GT(captured.size(), cells / min_share);
  capturing.set_captured_cells(captured);
  for (int step = 0; step < steps; ++step) {
    std::vector<double> streamed(kQ * captured.size());
    for (std::size_t k = 0; k < captured.size(); ++k) {
      double f[kQ];
      capturing.streamed_populations(static_cast<int>(captured[k] % nx),
                                     static_cast<int>(captured[k] / nx), f);
      for (int i = 0; i < kQ; ++i) streamed[i * captured.size() + k] = f[i];
    }
    plain.step();
    capturing.stream_collide();
    const CapturedCells& c = capturing.captured();
    const std::vector<double> collided = plain.post_collision_populations();
    for (std::size_t k = 0; k < captured.size(); ++k) {
      double f[kQ];
      for (int i = 0; i < kQ; ++i) {
        f[i] = streamed[i * captured.size() + k];
        ASSERT_EQ(c.streamed(i)[k], f[i]) << "cell " << captured[k] << " direction " << i;
        ASSERT_EQ(capturing.collided_populations()[c.collided_at(i)[k]], collided[i * cells + captured[k]])
            << "cell " << captured[k] << " direction " << i;
      }
      const CellMoments m = cell_moments(f, ax, ay);
      ASSERT_DOUBLE_EQ(c.rho()[k], m.rho);
      ASSERT_DOUBLE_EQ(c.ux()[k], m.ux);
      ASSERT_DOUBLE_EQ(c.uy()[k], m.uy);
      ASSERT_GT(c.tau()[k], 0.5);
    }
    capturing.finish_step();
    ASSERT_EQ(collided, capturing.post_collision_populations()) << "step " << step;
  }
}

TEST(CapturedCells, ShortRunsAreCapturedExactlyAa) { expect_capture_is_exact(StreamingScheme::kAa, 3, 5, 3); }
TEST(CapturedCells, ShortRunsAreCapturedExactlyPull) { expect_capture_is_exact(StreamingScheme::kPull, 2, 5, 3); }
TEST(CapturedCells, SparseRunsAreCapturedExactlyAa) { expect_capture_is_exact(StreamingScheme::kAa, 3, 40, 12); }
TEST(CapturedCells, SparseRunsAreCapturedExactlyPull) { expect_capture_is_exact(StreamingScheme::kPull, 2, 40, 12); }

}  // namespace
}  // namespace pf::lbm
