// The 3D pipe's time loop under fluid.streaming: aa against pull
// (docs/method.md section 9). The AA pattern evaluates the same expressions on
// the same values as the pull kernel, only in other memory slots, so the
// reference is the one-rank pull run and the tolerance is zero (EXPECT_EQ on
// doubles), after an odd and an even number of steps: with the LES, the
// bulk-velocity pump and the near-wall model (its moving wall reads each wall
// cell's last populations, its radial bins feed the next step), and with
// spheres (the IMB reads each covered cell's streamed populations and blends
// its collided ones, in the layout of the pass); on 1, 2 and 4 ranks (the
// neighbour pass returns what its seam cells wrote into the ghost planes); and
// resumed from a checkpoint written at an odd step on 2 ranks.
#include <gtest/gtest.h>
#include <omp.h>

#include <filesystem>
#include <string>
#include <vector>

#include "engine/sim/pipe_checkpoint.hpp"
#include "engine/sim/pipe_simulation.hpp"
#include "tests/engine/lbm/pipe_test_flows.hpp"
#include "tests/engine/lbm/thread_ring_communicator.hpp"
#include "tests/engine/sim/pipe_test_configs.hpp"

namespace pf::sim {
namespace {

struct Outcome {
  std::vector<double> populations;  // the whole pipe's, pull layout
  std::vector<double> spheres;      // position, velocity, omega, force of each
  double bulk_velocity = 0, acceleration = 0;
};

SimulationConfig with_streaming(SimulationConfig c, lbm::StreamingScheme streaming) {
  c.fluid.streaming = streaming;
  return c;
}

// Rank 0's view of a simulation: the populations gathered over the ranks.
Outcome outcome(PipeSimulation& s, SlabCommunicator& comm) {
  Outcome o;
  const lbm::PipeFluidSolver& fluid = s.fluid();
  const std::size_t rows = std::size_t(fluid.n()) * fluid.n();
  const std::vector<double> stored = fluid.stored_populations();
  std::vector<double> direction;
  for (int i = 0; i < lbm::D3Q19::kQ; ++i) {
    gather_rows_to_first(comm, fluid.slab(), rows,
                         std::span<const double>(stored).subspan(i * fluid.cells(), fluid.cells()),
                         direction);
    o.populations.insert(o.populations.end(), direction.begin(), direction.end());
  }
  if (s.spheres()) {
    for (std::size_t k = 0; k < s.spheres()->spheres().size(); ++k) {
      const dem::Sphere& sphere = s.spheres()->spheres()[k];
      for (int a = 0; a < 3; ++a)
        o.spheres.insert(o.spheres.end(), {sphere.position_m[a], sphere.velocity_m_s[a],
                                           sphere.omega_rad_s[a], s.last_loads()[k].force[a]});
    }
  }
  o.bulk_velocity = s.last_bulk_velocity();
  o.acceleration = fluid.body_acceleration()[0];
  return o;
}

Outcome run_on(int ranks, const SimulationConfig& config, int steps) {
  Outcome result;
  testing::run_on_thread_ring(ranks, [&](SlabCommunicator& comm) {
    omp_set_num_threads(1);
    PipeSimulation s(config, comm);
    for (int k = 0; k < steps; ++k) s.step();
    const Outcome o = outcome(s, comm);
    if (comm.is_first()) result = o;
  });
  return result;
}

using lbm::testing::differing;

void expect_same(const Outcome& pull, const Outcome& aa) {
  EXPECT_EQ(differing(pull.populations, aa.populations), 0u);
  EXPECT_EQ(differing(pull.spheres, aa.spheres), 0u);
  EXPECT_EQ(pull.bulk_velocity, aa.bulk_velocity);
  EXPECT_EQ(pull.acceleration, aa.acceleration);
}

void expect_aa_as_pull_on_one_two_four_ranks(const SimulationConfig& config, int steps) {
  const int before = omp_get_max_threads();
  const Outcome pull = run_on(1, with_streaming(config, lbm::StreamingScheme::kPull), steps);
  ASSERT_FALSE(pull.populations.empty());
  const SimulationConfig aa = with_streaming(config, lbm::StreamingScheme::kAa);
  for (const int ranks : {1, 2, 4}) {
    SCOPED_TRACE(ranks);
    expect_same(pull, run_on(ranks, aa, steps));
  }
  omp_set_num_threads(before);
}

SimulationConfig water() { return testing::small_pumped_pipe(0.013); }  // 13 planes

SimulationConfig water_with_wall_model(lbm::PopulationPrecision precision) {
  SimulationConfig c = water();
  c.fluid.wall_model = lbm::WallModel::kMixingLength;
  c.fluid.precision = precision;
  return c;
}

TEST(PipeAaStreaming, WaterOnOneTwoAndFourRanksIsThePullRunAfterOddAndEvenSteps) {
  for (const int steps : {21, 22}) {
    SCOPED_TRACE(steps);
    expect_aa_as_pull_on_one_two_four_ranks(water(), steps);
  }
}

TEST(PipeAaStreaming, WithTheWallModelIsThePullRun) {
  for (const lbm::PopulationPrecision precision :
       {lbm::PopulationPrecision::kFloat64, lbm::PopulationPrecision::kFloat32}) {
    SCOPED_TRACE(lbm::precision_name(precision));
    expect_aa_as_pull_on_one_two_four_ranks(water_with_wall_model(precision), 21);
  }
}

TEST(PipeAaStreaming, WithSpheresIsThePullRun) {
  const SimulationConfig spheres = testing::pumped_pipe_with_spheres();
  ASSERT_FALSE(spheres.particles.disks.empty());
  expect_aa_as_pull_on_one_two_four_ranks(spheres, 15);
}

// A checkpoint holds the pull layout (PipeFluidSolver::stored_populations), so
// one written after an odd AA step on 2 ranks resumes on 1 as the
// uninterrupted pull run.
TEST(PipeAaStreaming, ACheckpointAtAnOddStepResumesBitForBit) {
  const int before = omp_get_max_threads();
  const SimulationConfig config = testing::pumped_pipe_with_spheres();
  const SimulationConfig aa = with_streaming(config, lbm::StreamingScheme::kAa);
  const std::string path =
      (std::filesystem::temp_directory_path() / "pf_pipe_aa_odd_step.ck").string();
  CheckpointMeta meta;
  meta.scene_hash = "aa";
  testing::run_on_thread_ring(2, [&](SlabCommunicator& comm) {
    omp_set_num_threads(1);
    PipeSimulation s(aa, comm);
    for (int k = 0; k < 7; ++k) s.step();
    ASSERT_TRUE(s.fluid().streamed_in_place());
    write_pipe_checkpoint(path, s, meta);
  });
  omp_set_num_threads(1);
  PipeSimulation resumed(aa);
  restore_pipe_checkpoint(path, resumed, meta);
  for (int k = 7; k < 16; ++k) resumed.step();
  expect_same(run_on(1, with_streaming(config, lbm::StreamingScheme::kPull), 16),
              outcome(resumed, single_rank()));
  std::filesystem::remove(path);
  omp_set_num_threads(before);
}

}  // namespace
}  // namespace pf::sim
