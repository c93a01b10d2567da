// A coupled run is bit-identical for any OpenMP thread count: the fluid
// kernel (with the covered cells' solid term) runs blocks of rows in parallel
// and reduces its totals per row in order, the mapping sums the fractions per
// cell over the bodies in index order, and the IMB sums each body's load over
// its covers in cell order. About 700 covered cells, spread over the rows of
// both threads; LES on, so the solid term's tau* differs from cell to cell;
// one disk across the periodic seam. (Six disks: the mapping traces bodies in
// parallel only from 33 on, which the dense-bed runs exercise.) With the wall
// model the step runs the wall stress beside the particles' DEM and mapping
// on two threads, and the row blocks weigh covered cells more: beads along
// the bottom wall move the blocks' boundaries. A bed of more than 32 beads is
// traced on the threads, its DEM beside the fluid's rows without covered cells and the wall
// model. A run may change its thread count between steps.
#include <gtest/gtest.h>
#include <omp.h>

#include <string>
#include <vector>

#include "engine/dem/disk.hpp"
#include "engine/imb/imb_coupling.hpp"
#include "engine/lbm/numerical_blowup.hpp"
#include "tests/engine/sim/sim_test_configs.hpp"

namespace pf::sim {
namespace {

struct RunResult {
  std::vector<double> populations;
  std::vector<imb::BodyLoad> loads;
};

SimulationConfig six_disks() {
  SimulationConfig c = testing::viscous_box(160, 60, lbm::BoundaryY::kWalls);
  c.fluid.smagorinsky_constant = 0.14;
  testing::uniform_stream(c, 0.5);
  c.particles.density_kg_m3 = 2650;
  c.particles.disks = {{0.020, 0.015, 0.012, 0.1, 0.02},  {0.045, 0.030, 0.012, -0.1, 0.0},
                       {0.070, 0.020, 0.012, 0.0, -0.05}, {0.095, 0.040, 0.012, 0.05, 0.0},
                       {0.120, 0.015, 0.012, 0.0, 0.1},   {0.158, 0.035, 0.012, 0.2, 0.0}};
  return c;
}

// Beads on and just above the bottom wall, under the near-wall model.
SimulationConfig bed_row_under_wall_model() {
  SimulationConfig c = six_disks();
  c.fluid.wall_model = lbm::WallModel::kMixingLength;
  for (std::size_t k = 0; k < c.particles.disks.size(); ++k)
    c.particles.disks[k].y_m = 0.0065 + 0.002 * (k % 2);
  return c;
}

// Forty beads in two rows along the bottom wall, under the wall model: more than the 32 bodies
// above which the map traces on the threads, and the DEM then runs beside the fluid's free rows
// and the wall model.
SimulationConfig forty_beads_under_wall_model() {
  SimulationConfig c = six_disks();
  c.fluid.wall_model = lbm::WallModel::kMixingLength;
  c.particles.disks.clear();
  for (int k = 0; k < 40; ++k) {
    const int row = k / 20, column = k % 20;
    c.particles.disks.push_back({0.004 + 0.008 * column + 0.002 * row, 0.0035 + 0.008 * row, 0.006,
                                 0.05 * (k % 3 - 1), 0.01 * (k % 2)});
  }
  return c;
}

// Sets the OpenMP thread count for its lifetime, and restores it however the scope ends.
class ThreadCountForScope {
 public:
  explicit ThreadCountForScope(int threads) { omp_set_num_threads(threads); }
  ~ThreadCountForScope() { omp_set_num_threads(available_); }
  ThreadCountForScope(const ThreadCountForScope&) = delete;
  ThreadCountForScope& operator=(const ThreadCountForScope&) = delete;

 private:
  int available_ = omp_get_max_threads();
};

// A run that changes its thread count from step to step, as `pipeflow run` does while a frame is
// drawn beside it (app/background_film_recorder.hpp): a bed traced on the threads then switches
// between its two step orders, and a row of beads between the wall model beside its DEM and after
// it. The same bits as on one thread throughout.
RunResult run_with_thread_counts_in_turn(const SimulationConfig& c,
                                         const std::vector<int>& counts) {
  const ThreadCountForScope scope(counts.front());
  Simulation sim(c);
  for (int s = 0; s < 200; ++s) {
    omp_set_num_threads(counts[(s / 3) % counts.size()]);
    sim.step();
  }
  return {sim.fluid().post_collision_populations(), sim.last_loads()};
}

RunResult run_with_threads(const SimulationConfig& c, int threads) {
  return run_with_thread_counts_in_turn(c, {threads});
}

void expect_identical(const RunResult& one, const RunResult& other) {
  EXPECT_EQ(one.populations, other.populations);
  ASSERT_EQ(one.loads.size(), other.loads.size());
  for (std::size_t b = 0; b < one.loads.size(); ++b) {
    EXPECT_EQ(one.loads[b].fx, other.loads[b].fx) << "body " << b;
    EXPECT_EQ(one.loads[b].fy, other.loads[b].fy) << "body " << b;
    EXPECT_EQ(one.loads[b].torque, other.loads[b].torque) << "body " << b;
  }
}

TEST(ThreadCountIndependence, CoupledRunIsBitIdenticalOnOneAndTwoThreads) {
  const RunResult one = run_with_threads(six_disks(), 1);
  const RunResult two = run_with_threads(six_disks(), 2);
  expect_identical(one, two);
}

// The run of c on one, two and three threads, each against the first.
void expect_identical_on_one_two_and_three_threads(const SimulationConfig& c) {
  const RunResult one = run_with_threads(c, 1);
  const RunResult two = run_with_threads(c, 2);
  const RunResult three = run_with_threads(c, 3);
  expect_identical(one, two);
  expect_identical(one, three);
}

TEST(ThreadCountIndependence, BedRowUnderTheWallModelIsBitIdenticalOnOneTwoAndThreeThreads) {
  expect_identical_on_one_two_and_three_threads(bed_row_under_wall_model());
}

TEST(ThreadCountIndependence, ABedTracedOnTheThreadsIsBitIdenticalOnOneTwoAndThreeThreads) {
  const SimulationConfig c = forty_beads_under_wall_model();
  ASSERT_TRUE(imb::ImbCoupling::traces_in_parallel(c.particles.disks.size()));
  expect_identical_on_one_two_and_three_threads(c);
}

TEST(ThreadCountIndependence,
     ABedWhoseThreadCountChangesEveryFewStepsIsBitIdenticalToTheOneThreadRun) {
  const SimulationConfig c = forty_beads_under_wall_model();
  expect_identical(run_with_threads(c, 1), run_with_thread_counts_in_turn(c, {2, 1, 3, 1}));
}
TEST(ThreadCountIndependence,
     ABedRowWhoseThreadCountChangesEveryFewStepsIsBitIdenticalToTheOneThreadRun) {
  const SimulationConfig c = bed_row_under_wall_model();
  expect_identical(run_with_threads(c, 1), run_with_thread_counts_in_turn(c, {2, 1}));
}

struct BlowUp {
  long step = 0;
  std::string message;
};

// The blow-up that c's run meets within ten steps, on `threads` threads.
BlowUp blow_up_on(const SimulationConfig& c, int threads) {
  const ThreadCountForScope scope(threads);
  BlowUp blow_up;
  try {
    Simulation sim(c);
    for (int s = 0; s < 10; ++s) sim.step();
    ADD_FAILURE() << "no blow-up on " << threads << " threads";
  } catch (const lbm::NumericalBlowup& e) {
    blow_up = {e.step(), e.what()};
  }
  return blow_up;
}

// c blows up at step 1 with the same message on one thread and on two, and the message starts
// with `kind`.
void expect_same_blow_up_at_step_one(const SimulationConfig& c, const std::string& kind) {
  const BlowUp one = blow_up_on(c, 1), two = blow_up_on(c, 2);
  EXPECT_EQ(one.step, 1);
  EXPECT_EQ(two.step, one.step);
  EXPECT_EQ(two.message, one.message);
  EXPECT_EQ(one.message.rfind(kind + " at step 1", 0), 0u) << one.message;
}

// A particle that blows up is reported the same way on one thread and on two, where its check
// runs beside the wall model (a row of beads) or beside the free rows of the fluid (a bed traced
// on the threads): the speed bound is set so low that the first step's bead motion exceeds it.
TEST(ThreadCountIndependence, AParticleBlowUpReadsTheSameOnOneAndTwoThreads) {
  SimulationConfig c = bed_row_under_wall_model();
  c.max_particle_speed_m_s = 1e-9;
  expect_same_blow_up_at_step_one(c, "particle blow-up");
}
TEST(ThreadCountIndependence,
     AParticleBlowUpInABedTracedOnTheThreadsReadsTheSameOnOneAndTwoThreads) {
  SimulationConfig c = forty_beads_under_wall_model();
  c.max_particle_speed_m_s = 1e-9;
  expect_same_blow_up_at_step_one(c, "particle blow-up");
}

// A fluid out of its sane range in a bed traced on the threads is reported as the fluid's
// blow-up on two threads too, where the bed's DEM runs beside the fluid's free rows, even when
// the particles blow up in the same step (their speed bound is set below their motion, as
// above): one thread checks the fluid before the particles move. On two, the particles do not
// see the loads when the covered rows show the trouble (a speed bound below the flow's), and the
// fluid's check comes before anything they did with them when only the whole lattice does (a
// density bound above the fluid's: the covered rows alone cannot tell).
TEST(ThreadCountIndependence, AFluidBlowUpInABedTracedOnTheThreadsIsTheFluidsOnOneAndTwoThreads) {
  SimulationConfig fast = forty_beads_under_wall_model();
  fast.max_particle_speed_m_s = 1e-9;
  fast.sane_range.max_speed = 1e-6;
  expect_same_blow_up_at_step_one(fast, "numerical blow-up");
  SimulationConfig dense = forty_beads_under_wall_model();
  dense.max_particle_speed_m_s = 1e-9;
  dense.sane_range.min_density = 1.5;
  dense.sane_range.max_density = 3.0;
  expect_same_blow_up_at_step_one(dense, "numerical blow-up");
}

// Covered rows that show trouble keep a bed's particles from moving on their loads at all (on two
// threads, where the DEM would otherwise run beside the fluid's free rows): after the fluid's
// blow-up at step 1 the beads are where they started.
TEST(ThreadCountIndependence, CoveredRowsThatShowTroubleKeepABedsParticlesStill) {
  const ThreadCountForScope scope(2);
  SimulationConfig c = forty_beads_under_wall_model();
  c.sane_range.max_speed = 1e-6;
  Simulation sim(c);
  std::vector<dem::Disk> before(sim.particles()->disks().begin(), sim.particles()->disks().end());
  EXPECT_THROW(sim.step(), lbm::NumericalBlowup);
  const auto after = sim.particles()->disks();
  ASSERT_EQ(after.size(), before.size());
  for (std::size_t k = 0; k < after.size(); ++k) {
    EXPECT_EQ(after[k].position_m, before[k].position_m) << "bead " << k;
    EXPECT_EQ(after[k].velocity_m_s, before[k].velocity_m_s) << "bead " << k;
  }
}

}  // namespace
}  // namespace pf::sim
