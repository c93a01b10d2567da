// The 3D pipe split along its axis over ranks (engine/core/axis_slabs.hpp) gives
// the same run bit for bit as one rank (issue 13): every cell is updated from
// the previous lattice and the ghost planes alone, and every total - the
// pump's bulk velocity included - is summed plane by plane in global plane
// order. Reference: the one-rank run itself; the tolerance is zero (EXPECT_EQ
// on doubles). 13 planes split over 2 ranks (7 + 6) and 4 ranks (4 + 3 + 3 + 3),
// the ranks being threads of this process (thread_ring_communicator.hpp); a
// perturbed flow with the LES and the bulk-velocity pump on, 60 steps; once
// without and once with the near-wall model (whose radial-bin sums go through
// the same plane-ordered reduction), and once under float32 storage (the ghost
// planes carry the stored floats, so a seam cell reads its neighbour's bits).
#include <gtest/gtest.h>
#include <omp.h>

#include <atomic>
#include <vector>

#include "engine/sim/pipe_simulation.hpp"
#include "tests/engine/lbm/pipe_test_flows.hpp"
#include "tests/engine/lbm/thread_ring_communicator.hpp"
#include "tests/engine/sim/pipe_test_configs.hpp"

namespace pf::sim {
namespace {

SimulationConfig small_perturbed_pipe() { return testing::small_pumped_pipe(0.013); }  // 13 planes

struct PipeState {
  std::vector<double> populations;  // the whole pipe's, direction by direction
  lbm::PipeMacroscopic fields;
  FlowSample sample;
  double bulk_velocity = 0;
  std::vector<double> wall_model_velocity;
};

PipeState run_on(int ranks, lbm::WallModel model = lbm::WallModel::kNone,
                 lbm::PopulationPrecision precision = lbm::PopulationPrecision::kFloat64) {
  PipeState state;
  SimulationConfig config = small_perturbed_pipe();
  config.fluid.wall_model = model;
  config.fluid.precision = precision;
  testing::run_on_thread_ring(ranks, [&state, &config](SlabCommunicator& comm) {
    omp_set_num_threads(1);
    PipeSimulation simulation(config, comm);
    for (int s = 0; s < 60; ++s) simulation.step();
    const FlowSample sample = simulation.sample();
    const lbm::PipeMacroscopic& fields = simulation.whole_macroscopic();
    const lbm::PipeFluidSolver& fluid = simulation.fluid();
    const std::size_t rows = std::size_t(fluid.n()) * fluid.n();
    const std::vector<double> stored = fluid.stored_populations();
    std::vector<double> populations, direction;
    for (int i = 0; i < lbm::D3Q19::kQ; ++i) {
      gather_rows_to_first(comm, fluid.slab(), rows,
                           std::span<const double>(stored).subspan(i * fluid.cells(), fluid.cells()),
                           direction);
      populations.insert(populations.end(), direction.begin(), direction.end());
    }
    if (!comm.is_first()) return;
    state = {populations, fields, sample, simulation.last_bulk_velocity(), {}};
    if (const lbm::PipeMixingLengthModel* wall = simulation.wall_model())
      state.wall_model_velocity.assign(wall->bin_mean_velocity().begin(),
                                       wall->bin_mean_velocity().end());
  });
  return state;
}

using lbm::testing::differing;

void expect_bit_identical(const PipeState& one, const PipeState& many) {
  EXPECT_EQ(differing(one.populations, many.populations), 0u);
  EXPECT_EQ(differing(one.fields.ux, many.fields.ux), 0u);
  EXPECT_EQ(differing(one.fields.rho, many.fields.rho), 0u);
  EXPECT_EQ(one.bulk_velocity, many.bulk_velocity);
  EXPECT_EQ(one.sample.bulk_velocity_m_s, many.sample.bulk_velocity_m_s);
  EXPECT_EQ(one.sample.kinetic_energy_J, many.sample.kinetic_energy_J);
  EXPECT_EQ(one.sample.mass_kg, many.sample.mass_kg);
  EXPECT_EQ(one.sample.max_velocity_m_s, many.sample.max_velocity_m_s);
  EXPECT_EQ(one.sample.drive_acceleration_m_s2, many.sample.drive_acceleration_m_s2);
  EXPECT_EQ(differing(one.wall_model_velocity, many.wall_model_velocity), 0u);
}

TEST(PipeDecomposition, TwoAndFourRanksAreBitIdenticalToOne) {
  const int before = omp_get_max_threads();
  const PipeState one = run_on(1);
  ASSERT_EQ(one.populations.size(), 13u * 10 * 10 * lbm::D3Q19::kQ);
  // The run must have moved: a pump that did nothing would pass trivially.
  EXPECT_NE(one.sample.drive_acceleration_m_s2, 0.0);
  expect_bit_identical(one, run_on(2));
  expect_bit_identical(one, run_on(4));
  omp_set_num_threads(before);
}

TEST(PipeDecomposition, WithTheWallModelTwoAndFourRanksAreBitIdenticalToOne) {
  const int before = omp_get_max_threads();
  const PipeState one = run_on(1, lbm::WallModel::kMixingLength);
  ASSERT_FALSE(one.wall_model_velocity.empty());
  // The model must have acted: its run differs from the one without it.
  EXPECT_NE(differing(one.populations, run_on(1).populations), 0u);
  expect_bit_identical(one, run_on(2, lbm::WallModel::kMixingLength));
  expect_bit_identical(one, run_on(4, lbm::WallModel::kMixingLength));
  omp_set_num_threads(before);
}

TEST(PipeDecomposition, Float32StorageTwoAndFourRanksAreBitIdenticalToOne) {
  const int before = omp_get_max_threads();
  const lbm::PopulationPrecision f32 = lbm::PopulationPrecision::kFloat32;
  const PipeState one = run_on(1, lbm::WallModel::kMixingLength, f32);
  // Float32 storage must have acted: the stored values differ from float64's populations.
  EXPECT_NE(differing(one.populations, run_on(1, lbm::WallModel::kMixingLength).populations), 0u);
  expect_bit_identical(one, run_on(2, lbm::WallModel::kMixingLength, f32));
  expect_bit_identical(one, run_on(4, lbm::WallModel::kMixingLength, f32));
  omp_set_num_threads(before);
}

TEST(PipeDecomposition, MoreRanksThanPlanesIsRefused) {
  SimulationConfig c = small_perturbed_pipe();
  c.pipe.length_m = 0.002;  // 2 planes
  std::atomic<int> refused = 0;
  testing::run_on_thread_ring(3, [&](SlabCommunicator& comm) {
    try {
      PipeSimulation simulation(c, comm);
    } catch (const std::invalid_argument&) {
      ++refused;
    }
  });
  EXPECT_EQ(refused, 3);
}

}  // namespace
}  // namespace pf::sim
