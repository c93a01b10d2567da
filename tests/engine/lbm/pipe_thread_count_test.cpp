// The 3D pipe's kernel is bit-identical for any OpenMP thread count: every
// cell is updated from the previous lattice alone and the totals are reduced
// per row, then over rows in order (pipe_fluid_solver.cpp). A perturbed,
// forced flow with the LES on, 200 steps, on 1 and 2 threads: the populations
// and the step totals must be equal bit for bit (EXPECT_EQ on doubles), under
// float64 and under float32 storage.
#include <gtest/gtest.h>
#include <omp.h>

#include <vector>

#include "engine/lbm/pipe_fluid_solver.hpp"
#include "tests/engine/lbm/pipe_test_flows.hpp"

namespace pf::lbm {
namespace {

struct PipeRun {
  std::vector<double> populations;
  PipeStepTotals totals;
};

PipeRun run_with_threads(int threads, PopulationPrecision precision) {
  omp_set_num_threads(threads);
  PipeLatticeParameters lattice;
  lattice.nx = 12;
  lattice.diameter = 11.4;
  lattice.precision = precision;
  CollisionParameters collision;
  collision.smagorinsky_constant = 0.14;
  collision.tau0 = 0.51;
  PipeFluidSolver solver(lattice, collision);
  testing::initialize_perturbed_flow(solver, 7, 0.05, 0.01);
  solver.set_body_acceleration({1e-5, 0, 0});
  PipeRun run;
  for (int s = 0; s < 200; ++s) run.totals = solver.step();
  run.populations = solver.stored_populations();
  return run;
}

void expect_one_and_two_threads_bit_identical(PopulationPrecision precision) {
  const int before = omp_get_max_threads();
  const PipeRun one = run_with_threads(1, precision);
  const PipeRun two = run_with_threads(2, precision);
  omp_set_num_threads(before);
  EXPECT_EQ(one.totals.mass, two.totals.mass);
  EXPECT_EQ(one.totals.momentum[0], two.totals.momentum[0]);
  EXPECT_EQ(one.totals.max_speed2, two.totals.max_speed2);
  ASSERT_EQ(one.populations.size(), two.populations.size());
  std::size_t differing = 0;
  for (std::size_t i = 0; i < one.populations.size(); ++i)
    differing += one.populations[i] != two.populations[i];
  EXPECT_EQ(differing, 0u);
}

TEST(PipeThreadCount, OneAndTwoThreadsAreBitIdentical) {
  expect_one_and_two_threads_bit_identical(PopulationPrecision::kFloat64);
}

TEST(PipeThreadCount, Float32StorageOneAndTwoThreadsAreBitIdentical) {
  expect_one_and_two_threads_bit_identical(PopulationPrecision::kFloat32);
}

}  // namespace
}  // namespace pf::lbm
