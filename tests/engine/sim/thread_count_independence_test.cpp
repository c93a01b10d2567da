// A coupled run is bit-identical for any OpenMP thread count: the fluid
// kernel (with the covered cells' solid term) runs its rows in parallel and
// reduces its totals per row in order, the mapping merges in (cell, body)
// order, and the IMB sums each body's load over its covers in that order.
// About 700 covered cells, spread over the rows of both threads; LES on, so
// the solid term's tau* differs from cell to cell; one disk across the
// periodic seam. (Six disks: the mapping traces bodies in parallel only
// from 33 on, which the dense-bed runs exercise.)
#include <gtest/gtest.h>
#include <omp.h>

#include <vector>

#include "tests/engine/sim/sim_test_configs.hpp"

namespace pf::sim {
namespace {

struct RunResult {
  std::vector<double> populations;
  std::vector<imb::BodyLoad> loads;
};

RunResult run_with_threads(int threads) {
  omp_set_num_threads(threads);
  SimulationConfig c = testing::viscous_box(160, 60, lbm::BoundaryY::kWalls);
  c.fluid.smagorinsky_constant = 0.14;
  testing::uniform_stream(c, 0.5);
  c.particles.density_kg_m3 = 2650;
  c.particles.disks = {{0.020, 0.015, 0.012, 0.1, 0.02}, {0.045, 0.030, 0.012, -0.1, 0.0},
                       {0.070, 0.020, 0.012, 0.0, -0.05}, {0.095, 0.040, 0.012, 0.05, 0.0},
                       {0.120, 0.015, 0.012, 0.0, 0.1},   {0.158, 0.035, 0.012, 0.2, 0.0}};
  Simulation sim(c);
  for (int s = 0; s < 200; ++s) sim.step();
  return {sim.fluid().post_collision_populations(), sim.last_loads()};
}

TEST(ThreadCountIndependence, CoupledRunIsBitIdenticalOnOneAndTwoThreads) {
  const int available = omp_get_max_threads();
  const RunResult one = run_with_threads(1);
  const RunResult two = run_with_threads(2);
  omp_set_num_threads(available);
  EXPECT_EQ(one.populations, two.populations);
  ASSERT_EQ(one.loads.size(), two.loads.size());
  for (std::size_t b = 0; b < one.loads.size(); ++b) {
    EXPECT_EQ(one.loads[b].fx, two.loads[b].fx) << "body " << b;
    EXPECT_EQ(one.loads[b].fy, two.loads[b].fy) << "body " << b;
    EXPECT_EQ(one.loads[b].torque, two.loads[b].torque) << "body " << b;
  }
}

}  // namespace
}  // namespace pf::sim
