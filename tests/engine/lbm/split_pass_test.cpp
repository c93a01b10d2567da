// FluidSolver::collide_covered_rows() and collide_free_rows(): one stream_collide() in two
// parts, which Simulation::step runs with a bed's DEM beside the free rows. Every row's
// collision reads only the step's pre-collision state and writes only its own slots (pull: the
// other lattice; AA: the slots it read), and the totals are summed per row and then over rows
// in order, so the two parts (the covered rows split between two threads) give the same
// populations, covered-cell momenta and totals as the whole pass, bit for bit: covered rows
// first under AA, pull, float32 storage and slip walls with a wall stress (the wall model's
// kernel), and free rows first under AA; three steps, so both AA parities; covered cells on the
// wall rows and rows without any; and the covered rows' own totals equal to their rows' sum.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include "engine/lbm/fluid_solver.hpp"
#include "tests/engine/lbm/perturbed_state.hpp"

namespace pf::lbm {
namespace {

constexpr int kColumns = 61, kRows = 12;

FluidSolver solver_with_perturbed_state(StreamingScheme streaming, PopulationPrecision precision,
                                        BoundaryY boundary) {
  CollisionParameters p;
  p.op = CollisionOperator::kRegularized;
  p.tau0 = 0.52;
  p.smagorinsky_constant = 0.14;
  FluidSolver solver(kColumns, kRows, p, boundary, streaming, precision);
  solver.set_body_acceleration(2e-6, -1e-6);
  if (boundary == BoundaryY::kSlipWalls) {
    std::vector<double> bottom(kColumns), top(kColumns);
    for (int x = 0; x < kColumns; ++x) {
      bottom[x] = -1e-5 * (1.0 + 0.01 * x);
      top[x] = -2e-5 * (1.0 - 0.005 * x);
    }
    solver.set_wall_acceleration(bottom, top);
  }
  solver.restore_post_collision_populations(perturbed_equilibrium_state(kColumns, kRows, 3));
  return solver;
}

// Covered cells in rows 0, 1, 5, 6 and 11 (both wall rows among them), none in the others.
void cover_some_rows(FluidSolver& solver) {
  std::vector<std::uint32_t> cells;
  for (int y : {0, 1, 5, 6, 11})
    for (int x = (3 * y) % 7; x < kColumns; x += 4)
      cells.push_back(static_cast<std::uint32_t>(y * kColumns + x));
  solver.set_covered_cells(cells);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> fraction(0.0, 1.0), velocity(-0.03, 0.03);
  CoveredCells& covered = solver.covered();
  for (std::size_t k = 0; k < covered.size(); ++k) {
    covered.solid_fraction()[k] = k % 3 == 0 ? 1.0 : fraction(rng);
    covered.solid_velocity_x()[k] = velocity(rng);
    covered.solid_velocity_y()[k] = velocity(rng);
  }
}

void expect_same_totals(const FluidStepTotals& a, const FluidStepTotals& b) {
  EXPECT_EQ(a.mass, b.mass);
  EXPECT_EQ(a.momentum_x, b.momentum_x);
  EXPECT_EQ(a.momentum_y, b.momentum_y);
  EXPECT_EQ(a.max_speed2, b.max_speed2);
}

void expect_parts_equal_whole(StreamingScheme streaming, PopulationPrecision precision,
                              bool free_rows_first, BoundaryY boundary = BoundaryY::kWalls) {
  FluidSolver whole = solver_with_perturbed_state(streaming, precision, boundary);
  cover_some_rows(whole);
  FluidSolver parts = whole;
  for (int step = 0; step < 3; ++step) {
    const FluidStepTotals expected = whole.stream_collide();
    FluidStepTotals covered_rows;
    if (free_rows_first) {
      parts.collide_free_rows();
      covered_rows = parts.collide_covered_rows();
    } else {
      covered_rows = parts.collide_covered_rows();
      parts.collide_free_rows();
    }
    expect_same_totals(parts.row_pass_totals(), expected);
    FluidStepTotals sum;
    for (int y : {0, 1, 5, 6, 11}) {
      const FluidStepTotals& row = whole.row_totals()[y];
      sum.mass += row.mass;
      sum.momentum_x += row.momentum_x;
      sum.momentum_y += row.momentum_y;
      sum.max_speed2 = std::max(sum.max_speed2, row.max_speed2);
    }
    expect_same_totals(covered_rows, sum);
    const CoveredCells& a = whole.covered();
    const CoveredCells& b = parts.covered();
    for (std::size_t k = 0; k < a.size(); ++k) {
      ASSERT_EQ(a.gained_x()[k], b.gained_x()[k]) << "step " << step << " slot " << k;
      ASSERT_EQ(a.gained_y()[k], b.gained_y()[k]) << "step " << step << " slot " << k;
    }
    whole.finish_step();
    parts.finish_step();
    ASSERT_EQ(whole.post_collision_populations(), parts.post_collision_populations())
        << "step " << step;
  }
}

class SplitPass : public ::testing::Test {
 protected:
  // Two threads, so that the covered rows are split between them.
  void SetUp() override { omp_set_num_threads(2); }
  void TearDown() override { omp_set_num_threads(available_); }
  int available_ = omp_get_max_threads();
};

TEST_F(SplitPass, CoveredRowsThenFreeRowsAreTheWholePassAa) {
  expect_parts_equal_whole(StreamingScheme::kAa, PopulationPrecision::kFloat64, false);
}
TEST_F(SplitPass, FreeRowsThenCoveredRowsAreTheWholePassAa) {
  expect_parts_equal_whole(StreamingScheme::kAa, PopulationPrecision::kFloat64, true);
}
TEST_F(SplitPass, CoveredRowsThenFreeRowsAreTheWholePassPull) {
  expect_parts_equal_whole(StreamingScheme::kPull, PopulationPrecision::kFloat64, false);
}
TEST_F(SplitPass, CoveredRowsThenFreeRowsAreTheWholePassFloat32) {
  expect_parts_equal_whole(StreamingScheme::kAa, PopulationPrecision::kFloat32, false);
}
TEST_F(SplitPass, CoveredRowsThenFreeRowsAreTheWholePassUnderAWallStress) {
  expect_parts_equal_whole(StreamingScheme::kAa, PopulationPrecision::kFloat64, false,
                           BoundaryY::kSlipWalls);
}

}  // namespace
}  // namespace pf::lbm
