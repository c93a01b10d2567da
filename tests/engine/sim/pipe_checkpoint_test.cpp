// 3D pipe checkpoints (engine/sim/pipe_checkpoint.hpp): a run checkpointed half
// way, restored into a fresh simulation and stepped on ends bit-identical to the
// uninterrupted run (reference: that run; tolerance zero, EXPECT_EQ on
// doubles), also when the checkpoint was written by 2 ranks and resumed on 1
// or 3, and under float32 storage; a checkpoint of another scene, lattice or
// storage precision, or a damaged one, is refused.
#include <gtest/gtest.h>
#include <omp.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "engine/sim/pipe_checkpoint.hpp"
#include "tests/engine/lbm/thread_ring_communicator.hpp"
#include "tests/engine/sim/pipe_test_configs.hpp"

namespace pf::sim {
namespace {

constexpr int kSteps = 40;

// 9 planes
SimulationConfig small_pumped_pipe(lbm::WallModel model = lbm::WallModel::kNone,
                                   lbm::PopulationPrecision precision = lbm::PopulationPrecision::kFloat64) {
  SimulationConfig c = testing::small_pumped_pipe(0.009);
  c.fluid.wall_model = model;
  c.fluid.precision = precision;
  return c;
}

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("pf_pipe_checkpoint_" + name)).string();
}

CheckpointMeta meta_of(const std::string& hash) {
  CheckpointMeta meta;
  meta.scene_hash = hash;
  meta.application = "app-state";
  return meta;
}

struct Outcome {
  std::vector<double> populations;
  double bulk_velocity = 0, acceleration = 0;
};

Outcome outcome(const PipeSimulation& s) {
  return {s.fluid().stored_populations(), s.last_bulk_velocity(), s.fluid().body_acceleration()[0]};
}

Outcome uninterrupted(lbm::WallModel model = lbm::WallModel::kNone,
                      lbm::PopulationPrecision precision = lbm::PopulationPrecision::kFloat64) {
  omp_set_num_threads(1);
  PipeSimulation s(small_pumped_pipe(model, precision));
  for (int i = 0; i < kSteps; ++i) s.step();
  return outcome(s);
}

void expect_same(const Outcome& a, const Outcome& b) {
  ASSERT_EQ(a.populations.size(), b.populations.size());
  std::size_t differing = 0;
  for (std::size_t i = 0; i < a.populations.size(); ++i) differing += a.populations[i] != b.populations[i];
  EXPECT_EQ(differing, 0u);
  EXPECT_EQ(a.bulk_velocity, b.bulk_velocity);
  EXPECT_EQ(a.acceleration, b.acceleration);
}

// Half the steps on `write_ranks` ranks, a checkpoint, the rest on one rank.
Outcome resumed(int write_ranks, const std::string& path,
              lbm::WallModel model = lbm::WallModel::kNone,
              lbm::PopulationPrecision precision = lbm::PopulationPrecision::kFloat64) {
  testing::run_on_thread_ring(write_ranks, [&](SlabCommunicator& comm) {
    omp_set_num_threads(1);
    PipeSimulation s(small_pumped_pipe(model, precision), comm);
    for (int i = 0; i < kSteps / 2; ++i) s.step();
    write_pipe_checkpoint(path, s, meta_of("scene-a"));
  });
  PipeSimulation s(small_pumped_pipe(model, precision));
  const CheckpointMeta meta = restore_pipe_checkpoint(path, s, meta_of("scene-a"));
  EXPECT_EQ(meta.application, "app-state");
  EXPECT_EQ(meta.step_count, kSteps / 2);
  EXPECT_EQ(s.step_count(), kSteps / 2);
  for (int i = kSteps / 2; i < kSteps; ++i) s.step();
  return outcome(s);
}

TEST(PipeCheckpoint, ResumeIsBitIdenticalToTheUninterruptedRun) {
  const int before = omp_get_max_threads();
  const Outcome full = uninterrupted();
  expect_same(full, resumed(1, temp_path("one.ck")));
  expect_same(full, resumed(2, temp_path("two.ck")));
  omp_set_num_threads(before);
}

// The near-wall model's state (its radial-bin velocities) travels in the
// checkpoint: without it the resumed run's first step would see other
// relaxation times.
TEST(PipeCheckpoint, WithTheWallModelResumeIsBitIdentical) {
  const int before = omp_get_max_threads();
  const Outcome full = uninterrupted(lbm::WallModel::kMixingLength);
  expect_same(full, resumed(1, temp_path("model_one.ck"), lbm::WallModel::kMixingLength));
  expect_same(full, resumed(2, temp_path("model_two.ck"), lbm::WallModel::kMixingLength));
  // A checkpoint without the model's state is refused by a run with the model.
  const std::string path = temp_path("model_missing.ck");
  {
    PipeSimulation s(small_pumped_pipe());
    write_pipe_checkpoint(path, s, meta_of("scene-a"));
  }
  PipeSimulation with_model(small_pumped_pipe(lbm::WallModel::kMixingLength));
  EXPECT_THROW(restore_pipe_checkpoint(path, with_model, meta_of("scene-a")), CheckpointError);
  omp_set_num_threads(before);
}

// Under float32 storage the checkpoint holds the stored floats (widened
// exactly), so the resumed run is the uninterrupted one bit for bit; a scene of
// the other precision refuses it, and a float32 run refuses a float64 one.
TEST(PipeCheckpoint, Float32StorageResumeIsBitIdenticalAndTheOtherPrecisionIsRefused) {
  const int before = omp_get_max_threads();
  const lbm::PopulationPrecision f32 = lbm::PopulationPrecision::kFloat32;
  const Outcome full = uninterrupted(lbm::WallModel::kMixingLength, f32);
  for (double v : full.populations) ASSERT_EQ(static_cast<double>(static_cast<float>(v)), v);
  const std::string one = temp_path("f32_one.ck"), two = temp_path("f32_two.ck");
  expect_same(full, resumed(1, one, lbm::WallModel::kMixingLength, f32));
  expect_same(full, resumed(2, two, lbm::WallModel::kMixingLength, f32));
  PipeSimulation float64_run(small_pumped_pipe(lbm::WallModel::kMixingLength));
  try {
    restore_pipe_checkpoint(one, float64_run, meta_of("scene-a"));
    ADD_FAILURE() << "a float32 checkpoint was restored into a float64 run";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("stores float32 populations"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("fluid.precision: float64"), std::string::npos) << e.what();
  }
  const std::string float64_path = temp_path("f64_for_f32.ck");
  write_pipe_checkpoint(float64_path, float64_run, meta_of("scene-a"));
  PipeSimulation float32_run(small_pumped_pipe(lbm::WallModel::kMixingLength, f32));
  EXPECT_THROW(restore_pipe_checkpoint(float64_path, float32_run, meta_of("scene-a")), CheckpointError);
  omp_set_num_threads(before);
}

TEST(PipeCheckpoint, ResumeOnThreeRanksIsBitIdentical) {
  const int before = omp_get_max_threads();
  const Outcome full = uninterrupted();
  const std::string path = temp_path("three.ck");
  {
    omp_set_num_threads(1);
    PipeSimulation s(small_pumped_pipe());
    for (int i = 0; i < kSteps / 2; ++i) s.step();
    write_pipe_checkpoint(path, s, meta_of("scene-a"));
  }
  std::vector<double> gathered;
  testing::run_on_thread_ring(3, [&](SlabCommunicator& comm) {
    omp_set_num_threads(1);
    PipeSimulation s(small_pumped_pipe(), comm);
    restore_pipe_checkpoint(path, s, meta_of("scene-a"));
    for (int i = kSteps / 2; i < kSteps; ++i) s.step();
    const std::size_t rows = std::size_t(s.fluid().n()) * s.fluid().n();
    std::vector<double> direction, all;
    for (int i = 0; i < lbm::D3Q19::kQ; ++i) {
      gather_rows_to_first(comm, s.fluid().slab(), rows,
                           {s.fluid().current().direction(i), s.fluid().cells()}, direction);
      all.insert(all.end(), direction.begin(), direction.end());
    }
    if (comm.is_first()) gathered = all;
  });
  expect_same(full, {gathered, full.bulk_velocity, full.acceleration});
  omp_set_num_threads(before);
}

TEST(PipeCheckpoint, ForeignSceneOtherLatticeAndDamageAreRefused) {
  const std::string path = temp_path("refuse.ck");
  PipeSimulation s(small_pumped_pipe());
  s.step();
  write_pipe_checkpoint(path, s, meta_of("scene-a"));
  EXPECT_EQ(read_pipe_checkpoint_meta(path).step_count, 1);
  PipeSimulation fresh(small_pumped_pipe());
  EXPECT_THROW(restore_pipe_checkpoint(path, fresh, meta_of("scene-b")), CheckpointError);
  SimulationConfig longer = small_pumped_pipe();
  longer.pipe.length_m = 0.010;
  PipeSimulation other(longer);
  EXPECT_THROW(restore_pipe_checkpoint(path, other, meta_of("scene-a")), CheckpointError);
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekg(200);
    const char byte = static_cast<char>(f.get());
    f.seekp(200);
    f.put(static_cast<char>(~byte));  // one byte of the populations changed
  }
  EXPECT_THROW(restore_pipe_checkpoint(path, fresh, meta_of("scene-a")), CheckpointError);
  EXPECT_EQ(fresh.step_count(), 0);
}

// Their statistics are sampled every 5 steps.
SimulationConfig sphere_pipe() { return testing::pumped_pipe_with_spheres(); }

struct SphereOutcome {
  Outcome fluid;
  std::vector<double> spheres;  // every double of every sphere's state
  std::vector<double> history;  // keys and springs
  std::vector<double> diagnostics;  // loads, saltation records, statistics
};

void sample_every_fifth(PipeSimulation& s) {
  if (s.step_count() % 5 == 0) s.sample_particles();
}

SphereOutcome sphere_outcome(const PipeSimulation& s) {
  SphereOutcome o{outcome(s), {}, {}, {}};
  for (const dem::Sphere& sphere : s.spheres()->spheres()) {
    for (const Eigen::Vector3d* v :
         {&sphere.position_m, &sphere.velocity_m_s, &sphere.omega_rad_s, &sphere.hydro_force_N,
          &sphere.hydro_torque_N_m, &sphere.contact_force_N, &sphere.contact_torque_N_m})
      o.spheres.insert(o.spheres.end(), v->data(), v->data() + 3);
    o.spheres.insert(o.spheres.end(), sphere.orientation.coeffs().data(),
                     sphere.orientation.coeffs().data() + 4);
  }
  for (const dem::SphereContactHistoryEntry& e : s.spheres()->history().entries()) {
    o.history.insert(o.history.end(), {double(e.key.first_id), double(e.key.second_id)});
    o.history.insert(o.history.end(), e.tangential_spring_m.data(), e.tangential_spring_m.data() + 3);
    o.history.insert(o.history.end(), e.rolling_spring_torque_N_m.data(),
                     e.rolling_spring_torque_N_m.data() + 3);
  }
  for (const imb::SphereLoad& l : s.last_loads()) {
    o.diagnostics.insert(o.diagnostics.end(), l.force.begin(), l.force.end());
    o.diagnostics.insert(o.diagnostics.end(), l.torque.begin(), l.torque.end());
  }
  for (const diag::SaltationRecord& r : s.saltation().records())
    o.diagnostics.insert(o.diagnostics.end(), {double(r.id), double(r.saltated), double(r.order),
                                               r.first_saltation_time_s, r.max_lift_m});
  const diag::ParticleStatistics& stats = s.particle_statistics();
  for (const std::vector<double>* v :
       {&stats.sum_vx_m_s(), &stats.times_s(), &stats.swarm_vx_m_s()})
    o.diagnostics.insert(o.diagnostics.end(), v->begin(), v->end());
  o.diagnostics.push_back(s.dem_substeps());
  o.diagnostics.push_back(s.spheres()->time_s());
  return o;
}

void expect_same(const SphereOutcome& a, const SphereOutcome& b) {
  expect_same(a.fluid, b.fluid);
  EXPECT_EQ(a.spheres, b.spheres);
  EXPECT_EQ(a.history, b.history);
  EXPECT_EQ(a.diagnostics, b.diagnostics);
}

// Reference: the uninterrupted one-rank run; tolerance zero. At the checkpoint the
// springs are loaded (history entries exist) and the thrown sphere has saltated, so the
// file must carry them for the rest to match.
TEST(PipeCheckpoint, WithSpheresResumeIsBitIdenticalAlsoFromTwoRanks) {
  const int before = omp_get_max_threads();
  omp_set_num_threads(1);
  SphereOutcome full;
  {
    PipeSimulation s(sphere_pipe());
    for (int i = 0; i < kSteps; ++i) {
      s.step();
      sample_every_fifth(s);
    }
    full = sphere_outcome(s);
  }
  for (int write_ranks : {1, 2}) {
    const std::string path = temp_path("spheres_" + std::to_string(write_ranks) + ".ck");
    std::size_t contacts_at_checkpoint = 0;
    int saltated_at_checkpoint = 0;
    testing::run_on_thread_ring(write_ranks, [&](SlabCommunicator& comm) {
      omp_set_num_threads(1);
      PipeSimulation s(sphere_pipe(), comm);
      for (int i = 0; i < kSteps / 2; ++i) {
        s.step();
        sample_every_fifth(s);
      }
      write_pipe_checkpoint(path, s, meta_of("scene-a"));
      if (comm.is_first()) {
        contacts_at_checkpoint = s.spheres()->history().size();
        saltated_at_checkpoint = s.saltation().saltation_count();
      }
    });
    EXPECT_GE(contacts_at_checkpoint, 3u);
    EXPECT_GE(saltated_at_checkpoint, 1);
    PipeSimulation s(sphere_pipe());
    restore_pipe_checkpoint(path, s, meta_of("scene-a"));
    for (int i = kSteps / 2; i < kSteps; ++i) {
      s.step();
      sample_every_fifth(s);
    }
    SCOPED_TRACE(write_ranks);
    expect_same(full, sphere_outcome(s));
  }
  omp_set_num_threads(before);
}

// A checkpoint with other spheres (or none) than the scene's is refused, the run unchanged.
TEST(PipeCheckpoint, OtherSpheresAreRefused) {
  const std::string path = temp_path("spheres_refuse.ck");
  {
    PipeSimulation s(sphere_pipe());
    s.step();
    write_pipe_checkpoint(path, s, meta_of("scene-a"));
  }
  SimulationConfig fewer = sphere_pipe();
  fewer.particles.disks.pop_back();
  PipeSimulation two(fewer);
  EXPECT_THROW(restore_pipe_checkpoint(path, two, meta_of("scene-a")), CheckpointError);
  SimulationConfig larger = sphere_pipe();
  larger.particles.disks[2].diameter_m = 0.0061;
  PipeSimulation other(larger);
  EXPECT_THROW(restore_pipe_checkpoint(path, other, meta_of("scene-a")), CheckpointError);
  SimulationConfig water = sphere_pipe();
  water.particles.disks.clear();
  PipeSimulation none(water);
  EXPECT_THROW(restore_pipe_checkpoint(path, none, meta_of("scene-a")), CheckpointError);
  EXPECT_EQ(two.step_count(), 0);
  EXPECT_EQ(other.step_count(), 0);
}

}  // namespace
}  // namespace pf::sim
