// Checkpoints: a restored run continues bit for bit; foreign, truncated, corrupt and
// other-version files are refused with clear messages; a failed write keeps the old file.
#include "engine/sim/checkpoint.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "engine/sim/simulation.hpp"

namespace pf::sim {
namespace {

namespace fs = std::filesystem;

// A 64 x 32 mm pipe section, LES on (tau0 = 0.503), the bulk-velocity drive, and three 6 mm
// disks in a touching row on the bottom wall: wall and disk contacts keep spring history.
SimulationConfig contact_row_scene(int particle_count = 3, double length_m = 0.064) {
  SimulationConfig c;
  c.lattice.dx_m = 1e-3;
  c.lattice.dt_s = 1e-5;
  c.lattice.thickness_m = 1e-3;
  c.pipe.length_m = length_m;
  c.pipe.diameter_m = 0.032;
  c.fluid.viscosity_m2_s = 1e-4;
  c.fluid.smagorinsky_constant = 0.14;
  c.initial_flow.velocity_m_s = 0.3;
  c.drive.mode = lbm::DriveMode::kBulkVelocity;
  c.drive.target_bulk_velocity_m_s = 0.3;
  c.drive.response_time_s = 1e-3;
  c.particles.layout = ParticleLayout::kBedRow;
  c.particles.count = particle_count;
  c.particles.diameter_m = 0.006;
  c.particles.gap_radii = 0.0;
  c.particles.first_x_m = 0.01;
  // Ten times the weight keeps the disks pressed onto the wall and each other
  // (the near-wall model lifts them otherwise): contacts with loaded springs
  // at the checkpoint.
  c.gravity_m_s2 = {0.0, -98.1};
  return c;
}

constexpr long kSteps = 200;
constexpr long kSampleEvery = 10;

void advance(Simulation& sim, long steps) {
  for (long k = 0; k < steps; ++k) {
    sim.step();
    if (sim.step_count() % kSampleEvery == 0) sim.sample_particles();
  }
}

std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }

void expect_same_bits(const std::vector<double>& a, const std::vector<double>& b,
                      const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  std::size_t differing = 0;
  for (std::size_t k = 0; k < a.size(); ++k) differing += bits(a[k]) != bits(b[k]);
  EXPECT_EQ(differing, 0u) << what << ": " << differing << " of " << a.size() << " differ";
}

void expect_same_disk(const dem::Disk& a, const dem::Disk& b) {
  EXPECT_EQ(a.id, b.id);
  const double fa[] = {a.position_m.x(),    a.position_m.y(),      a.velocity_m_s.x(),
                       a.velocity_m_s.y(),  a.angle_rad,           a.omega_rad_s,
                       a.radius_m,          a.thickness_m,         a.mass_kg,
                       a.inertia_kg_m2,     a.hydro_force_N.x(),   a.hydro_force_N.y(),
                       a.hydro_torque_N_m,  a.contact_force_N.x(), a.contact_force_N.y(),
                       a.contact_torque_N_m};
  const double fb[] = {b.position_m.x(),    b.position_m.y(),      b.velocity_m_s.x(),
                       b.velocity_m_s.y(),  b.angle_rad,           b.omega_rad_s,
                       b.radius_m,          b.thickness_m,         b.mass_kg,
                       b.inertia_kg_m2,     b.hydro_force_N.x(),   b.hydro_force_N.y(),
                       b.hydro_torque_N_m,  b.contact_force_N.x(), b.contact_force_N.y(),
                       b.contact_torque_N_m};
  for (std::size_t k = 0; k < std::size(fa); ++k)
    EXPECT_EQ(bits(fa[k]), bits(fb[k])) << "disk " << a.id << " field " << k;
}

void expect_same_run(const Simulation& a, const Simulation& b) {
  EXPECT_EQ(a.step_count(), b.step_count());
  expect_same_bits(a.fluid().post_collision_populations(), b.fluid().post_collision_populations(),
                   "fluid populations");
  EXPECT_EQ(bits(a.drive().integral()), bits(b.drive().integral()));
  EXPECT_EQ(bits(a.drive().acceleration()), bits(b.drive().acceleration()));
  EXPECT_EQ(bits(a.last_bulk_velocity()), bits(b.last_bulk_velocity()));
  ASSERT_TRUE(a.has_particles() && b.has_particles());
  const auto da = a.particles()->disks();
  const auto db = b.particles()->disks();
  ASSERT_EQ(da.size(), db.size());
  for (std::size_t k = 0; k < da.size(); ++k) expect_same_disk(da[k], db[k]);
  EXPECT_EQ(bits(a.particles()->time_s()), bits(b.particles()->time_s()));
  const auto ha = a.particles()->history().entries();
  const auto hb = b.particles()->history().entries();
  ASSERT_EQ(ha.size(), hb.size());
  for (std::size_t k = 0; k < ha.size(); ++k) {
    EXPECT_EQ(ha[k].key, hb[k].key);
    EXPECT_EQ(bits(ha[k].tangential_spring_m), bits(hb[k].tangential_spring_m));
    EXPECT_EQ(bits(ha[k].rolling_spring_torque_N_m), bits(hb[k].rolling_spring_torque_N_m));
  }
  ASSERT_EQ(a.last_loads().size(), b.last_loads().size());
  for (std::size_t k = 0; k < a.last_loads().size(); ++k) {
    EXPECT_EQ(bits(a.last_loads()[k].fx), bits(b.last_loads()[k].fx));
    EXPECT_EQ(bits(a.last_loads()[k].fy), bits(b.last_loads()[k].fy));
    EXPECT_EQ(bits(a.last_loads()[k].torque), bits(b.last_loads()[k].torque));
  }
  const auto& sa = a.saltation().records();
  const auto& sb = b.saltation().records();
  ASSERT_EQ(sa.size(), sb.size());
  for (std::size_t k = 0; k < sa.size(); ++k) {
    EXPECT_EQ(sa[k].saltated, sb[k].saltated);
    EXPECT_EQ(sa[k].order, sb[k].order);
    EXPECT_EQ(bits(sa[k].max_lift_m), bits(sb[k].max_lift_m));
    EXPECT_EQ(bits(sa[k].first_saltation_time_s), bits(sb[k].first_saltation_time_s));
  }
  const auto& pa = a.particle_statistics();
  const auto& pb = b.particle_statistics();
  expect_same_bits(pa.sum_vx_m_s(), pb.sum_vx_m_s(), "statistics sum_vx");
  expect_same_bits(pa.final_vx_m_s(), pb.final_vx_m_s(), "statistics last_vx");
  expect_same_bits(pa.times_s(), pb.times_s(), "statistics times");
  expect_same_bits(pa.swarm_vx_m_s(), pb.swarm_vx_m_s(), "statistics swarm_vx");
}

constexpr const char* kSceneHash = "0123456789abcdef";

class CheckpointTest : public ::testing::Test {
 protected:
  // A checkpoint of `config` after `steps` steps with kSceneHash, in good.pfck; returns its path.
  std::string write_good_checkpoint(const SimulationConfig& config, long steps) const {
    Simulation sim(config);
    advance(sim, steps);
    CheckpointMeta meta;
    meta.scene_hash = kSceneHash;
    const std::string good = path("good.pfck");
    write_checkpoint(good, sim, meta);
    return good;
  }

  // A checkpoint after `steps` steps of config, resumed for as many, ends where
  // `straight` (2 * steps straight steps) did, in every bit. Returns the checkpoint.
  std::string expect_restart_is_bit_identical(const Simulation& straight,
                                              const SimulationConfig& config, long steps) const {
    const std::string file = write_good_checkpoint(config, steps);
    CheckpointMeta meta;
    meta.scene_hash = kSceneHash;
    Simulation resumed(config);
    restore_checkpoint(file, resumed, meta);
    advance(resumed, steps);
    expect_same_run(straight, resumed);
    return file;
  }

  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("pf_checkpoint_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  static std::string read_bytes(const std::string& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  static void write_bytes(const std::string& file, const std::string& bytes) {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }

  // The message of the CheckpointError that restoring `file` into a fresh run throws.
  static std::string refusal(const std::string& file, const SimulationConfig& config,
                             const std::string& scene_hash) {
    Simulation sim(config);
    const std::vector<double> before = sim.fluid().post_collision_populations();
    CheckpointMeta expected;
    expected.scene_hash = scene_hash;
    try {
      restore_checkpoint(file, sim, expected);
    } catch (const CheckpointError& e) {
      EXPECT_EQ(sim.step_count(), 0) << "a refused restore changed the run";
      EXPECT_EQ(sim.fluid().post_collision_populations(), before) << "a refused restore changed the run";
      return e.what();
    }
    ADD_FAILURE() << "restoring " << file << " was not refused";
    return {};
  }

  fs::path dir_;
};

// Reference: bit reproducibility (ordered reductions, fixed substep count): the state after
// N/2 steps + checkpoint + restore into a fresh Simulation + N/2 steps equals the state after
// N straight steps in every bit.
TEST_F(CheckpointTest, HalfRunCheckpointRestoreHalfRunIsBitIdentical) {
  const SimulationConfig config = contact_row_scene();
  Simulation straight(config);
  advance(straight, kSteps);

  Simulation first_half(config);
  advance(first_half, kSteps / 2);
  ASSERT_GT(first_half.particles()->history().size(), 0u) << "the scene should keep contacts";
  bool any_spring = false;
  for (const auto& e : first_half.particles()->history().entries())
    any_spring = any_spring || e.tangential_spring_m != 0.0;
  EXPECT_TRUE(any_spring) << "the tangential springs should be loaded at the checkpoint";

  CheckpointMeta meta;
  meta.scene_hash = kSceneHash;
  meta.application = std::string("next_frame=42\0binary", 20);
  const std::string file = path("run.pfck");
  write_checkpoint(file, first_half, meta);
  EXPECT_FALSE(fs::exists(file + ".tmp"));

  Simulation resumed(config);
  const CheckpointMeta restored = restore_checkpoint(file, resumed, meta);
  EXPECT_EQ(restored.application, meta.application);
  EXPECT_EQ(restored.step_count, kSteps / 2);
  expect_same_run(first_half, resumed);

  advance(resumed, kSteps / 2);
  expect_same_run(straight, resumed);
}

// coupling.remap_distance_cells: the map lags the disks, and a restart traces each disk where
// the run last traced it (the checkpoint's TRCE section), so it still continues bit for bit.
TEST_F(CheckpointTest, ALaggedMapResumesBitIdentical) {
  SimulationConfig config = contact_row_scene();
  config.gravity_m_s2 = {0.0, -9.81};  // the flow moves the disks about 1e-4 cells a step
  config.coupling.remap_distance = 2e-3;
  Simulation straight(config);
  advance(straight, kSteps);
  Simulation first_half(config);
  const auto start = first_half.coupling().traced_positions();
  advance(first_half, kSteps / 2);
  // There is a lag to restore: some disk was traced again since the start (a restart that
  // kept the start's traces would differ), and some disk was last traced away from where it is.
  const auto traced = first_half.coupling().traced_positions();
  const auto disks = first_half.particles()->disks();
  ASSERT_EQ(traced.size(), disks.size());
  bool retraced = false, lagging = false;
  for (std::size_t k = 0; k < disks.size(); ++k) {
    retraced = retraced || traced[k].x != start[k].x;
    lagging =
        lagging || traced[k].x != first_half.units().length_to_lattice(disks[k].position_m.x());
  }
  EXPECT_TRUE(retraced);
  EXPECT_TRUE(lagging);

  CheckpointMeta meta;
  meta.scene_hash = kSceneHash;
  const std::string file = path("lagged.pfck");
  write_checkpoint(file, first_half, meta);
  Simulation resumed(config);
  restore_checkpoint(file, resumed, meta);
  advance(resumed, kSteps / 2);
  expect_same_run(straight, resumed);
}

// A bed layout of twelve 4-6 mm disks deposited on the floor of the same section.
SimulationConfig bed_scene() {
  SimulationConfig c = contact_row_scene();
  c.gravity_m_s2 = {0.0, -9.81};
  c.particles.layout = ParticleLayout::kBed;
  c.particles.count = 12;
  c.particles.bed.sizes.min_diameter_m = 0.004;
  c.particles.bed.sizes.max_diameter_m = 0.006;
  c.particles.contact.normal_stiffness_N_m = 7.5e5;
  c.particles.contact.tangential_stiffness_N_m = 7.5e5;
  return c;
}

// A resumed bed is deposited but not settled again (InitialBed::kForRestore): its disks before
// the restore are the deposit's, it refuses to step until restored, and after the restore it
// carries the first run's settling report and continues bit for bit.
TEST_F(CheckpointTest, AResumedBedIsNotSettledAgainAndContinuesBitIdentical) {
  const SimulationConfig config = bed_scene();
  constexpr long kBedSteps = 40;
  Simulation straight(config);
  ASSERT_TRUE(straight.bed_settling().has_value());
  ASSERT_GT(straight.bed_settling()->settling_time_s, 0.0);
  advance(straight, kBedSteps);

  Simulation first_half(config);
  advance(first_half, kBedSteps / 2);
  CheckpointMeta meta;
  meta.scene_hash = kSceneHash;
  const std::string file = path("bed.pfck");
  write_checkpoint(file, first_half, meta);

  Simulation resumed(config, InitialBed::kForRestore);
  EXPECT_FALSE(resumed.bed_settling().has_value());
  const std::vector<dem::Disk> deposited = initial_disks(config);
  ASSERT_EQ(resumed.particles()->disks().size(), deposited.size());
  for (std::size_t k = 0; k < deposited.size(); ++k)
    EXPECT_EQ(resumed.particles()->disks()[k].position_m, deposited[k].position_m) << "disk " << k;
  EXPECT_THROW(resumed.step(), std::logic_error);

  restore_checkpoint(file, resumed, meta);
  ASSERT_TRUE(resumed.bed_settling().has_value());
  EXPECT_EQ(bits(resumed.bed_settling()->settling_time_s),
            bits(straight.bed_settling()->settling_time_s));
  EXPECT_EQ(bits(resumed.bed_settling()->max_speed_m_s),
            bits(straight.bed_settling()->max_speed_m_s));
  EXPECT_EQ(resumed.bed_settling()->at_rest, straight.bed_settling()->at_rest);
  advance(resumed, kBedSteps / 2);
  expect_same_run(straight, resumed);
}

// A bed's state without its settling report (a checkpoint of another layout's run) is refused.
TEST_F(CheckpointTest, ABedStateWithoutItsSettlingReportIsRefused) {
  const SimulationConfig config = bed_scene();
  const Simulation source(config);
  Simulation target(config, InitialBed::kForRestore);
  SimulationState state;
  state.populations.assign(source.fluid().population_count(), 0.0);
  state.row_relaxation.assign(static_cast<std::size_t>(source.ny()), 0.6);
  const auto disks = source.particles()->disks();
  state.particles.bodies.assign(disks.begin(), disks.end());
  EXPECT_THROW(target.restore_state(state), std::invalid_argument);
  EXPECT_THROW(target.step(), std::logic_error) << "a refused restore leaves it unrestored";
}

// The AA lattice holds streamed populations after an odd step count; the
// checkpoint stores the post-collision state in the pull layout either way,
// so a run checkpointed there resumes bit for bit, and the pull kernel
// resumes it too (to round-off: the schemes agree to 1e-12,
// tests/engine/lbm/streaming_scheme_test.cpp).
TEST_F(CheckpointTest, OddStepAaCheckpointResumesBitIdenticalAndUnderThePullKernel) {
  SimulationConfig config = contact_row_scene();
  config.fluid.streaming = lbm::StreamingScheme::kAa;
  constexpr long kOdd = 51;
  Simulation straight(config);
  advance(straight, 2 * kOdd);
  const std::string file = expect_restart_is_bit_identical(straight, config, kOdd);
  CheckpointMeta meta;
  meta.scene_hash = kSceneHash;

  SimulationConfig pull_config = config;
  pull_config.fluid.streaming = lbm::StreamingScheme::kPull;
  Simulation pull(pull_config);
  restore_checkpoint(file, pull, meta);
  advance(pull, kOdd);
  const std::vector<double> a = straight.fluid().post_collision_populations();
  const std::vector<double> b = pull.fluid().post_collision_populations();
  ASSERT_EQ(a.size(), b.size());
  double worst = 0;
  for (std::size_t k = 0; k < a.size(); ++k) worst = std::max(worst, std::abs(a[k] - b[k]));
  EXPECT_LT(worst, 1e-12);
}

// Under float32 storage the checkpoint holds the stored f_i - w_i themselves
// (each a float32), so the restart is bit for bit there too; a checkpoint is
// refused by a scene of the other precision, with the key to change.
TEST_F(CheckpointTest, Float32StorageResumesBitIdenticalAndRefusesTheOtherPrecision) {
  SimulationConfig config = contact_row_scene();
  config.fluid.precision = lbm::PopulationPrecision::kFloat32;
  constexpr long kOdd = 51;
  Simulation straight(config);
  advance(straight, 2 * kOdd);
  const std::string file = expect_restart_is_bit_identical(straight, config, kOdd);

  EXPECT_NE(refusal(file, contact_row_scene(), kSceneHash)
                .find("stores float32 populations, this scene asks for fluid.precision: float64"),
            std::string::npos);
  const std::string float64_file = write_good_checkpoint(contact_row_scene(), kOdd);
  EXPECT_NE(refusal(float64_file, config, kSceneHash)
                .find("stores float64 populations, this scene asks for fluid.precision: float32"),
            std::string::npos);
}

TEST_F(CheckpointTest, MetaRoundTrips) {
  Simulation sim(contact_row_scene());
  advance(sim, 3);
  CheckpointMeta meta;
  meta.scene_hash = hash_hex(fnv1a_64("scene text"));
  meta.application = std::string("\0\1\2 schedule", 12);
  const std::string file = path("meta.pfck");
  write_checkpoint(file, sim, meta);
  const CheckpointMeta read = read_checkpoint_meta(file);
  EXPECT_EQ(read.format_version, kCheckpointFormatVersion);
  EXPECT_EQ(read.scene_hash, meta.scene_hash);
  EXPECT_EQ(read.application, meta.application);
  EXPECT_EQ(read.step_count, 3);
  EXPECT_EQ(bits(read.time_s), bits(sim.time_s()));
  EXPECT_EQ(read.nx, 64);
  EXPECT_EQ(read.ny, 32);
  EXPECT_EQ(read.particle_count, 3u);
  // FNV-1a 64 reference values (the published test vectors).
  EXPECT_EQ(fnv1a_64(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(fnv1a_64("a"), 0xaf63dc4c8601ec8cULL);
}

TEST_F(CheckpointTest, ForeignTruncatedCorruptAndOtherVersionFilesAreRefused) {
  const SimulationConfig config = contact_row_scene();
  const std::string good = write_good_checkpoint(config, 5);
  const std::string bytes = read_bytes(good);

  EXPECT_NE(refusal(good, config, "fedcba9876543210")
                .find("was written by scene hash 0123456789abcdef, this scene is fedcba9876543210"),
            std::string::npos);

  const std::string truncated = path("truncated.pfck");
  for (const std::size_t size :
       {std::size_t{0}, std::size_t{6}, bytes.size() / 2, bytes.size() - 20, bytes.size() - 1}) {
    write_bytes(truncated, bytes.substr(0, size));
    const std::string message = refusal(truncated, config, kSceneHash);
    EXPECT_NE(message.find("truncated"), std::string::npos) << size << ": " << message;
    EXPECT_NE(message.find(truncated), std::string::npos) << message;
    EXPECT_THROW(read_checkpoint_meta(truncated), CheckpointError);
  }

  const std::string flipped = path("flipped.pfck");
  for (const std::size_t at : {bytes.size() / 2, std::size_t{30}, bytes.size() - 3}) {
    std::string corrupt = bytes;
    corrupt[at] = static_cast<char>(corrupt[at] ^ 0x10);
    write_bytes(flipped, corrupt);
    const std::string message = refusal(flipped, config, kSceneHash);
    EXPECT_NE(message.find("corrupt"), std::string::npos) << at << ": " << message;
    EXPECT_THROW(read_checkpoint_meta(flipped), CheckpointError);
  }

  std::string other_version = bytes;
  other_version[4] = 7;
  const std::string versioned = path("version.pfck");
  write_bytes(versioned, other_version);
  EXPECT_NE(refusal(versioned, config, kSceneHash)
                .find("has format version 7, this pipeflow reads version " +
                      std::to_string(kCheckpointFormatVersion)),
            std::string::npos);

  std::string other_magic = bytes;
  other_magic[0] = 'X';
  const std::string foreign = path("foreign.pfck");
  write_bytes(foreign, other_magic);
  EXPECT_NE(refusal(foreign, config, kSceneHash).find("is not a pipeflow checkpoint"),
            std::string::npos);

  EXPECT_NE(refusal(path("missing.pfck"), config, kSceneHash).find("cannot open checkpoint"),
            std::string::npos);
  // Same scene hash but another lattice or particle count (a caller's hash that missed them).
  EXPECT_NE(refusal(good, contact_row_scene(3, 0.080), kSceneHash)
                .find("holds a 64 x 32 lattice, this scene has 80 x 32"),
            std::string::npos);
  EXPECT_NE(
      refusal(good, contact_row_scene(2), kSceneHash).find("holds 3 particles, this scene has 2"),
      std::string::npos);
}

// Found by fuzz/checkpoint_fuzzer.cpp: a file with a valid checksum but a disk far outside the
// pipe (or of another size, or not finite) reached the coupling's float-to-int cell indices
// (undefined behaviour) instead of being refused.
TEST_F(CheckpointTest, ForgedDisksWithAValidChecksumAreRefused) {
  const SimulationConfig config = contact_row_scene();
  const std::string bytes = read_bytes(write_good_checkpoint(config, 2));
  // PART: tag, length, dem time, substeps, disk count, then disk 1: id, x, y, vx, vy, angle,
  // omega, radius.
  const std::size_t disk_1 = bytes.find("PART") + 4 + 8 + 8 + 4 + 8;
  const std::size_t x_at = disk_1 + 4, radius_at = disk_1 + 4 + 6 * 8;
  const auto forged = [&](std::size_t at, double value) {
    std::string b = bytes;
    std::memcpy(b.data() + at, &value, sizeof value);
    constexpr std::size_t kEndSection = 4 + 8 + 8;
    const std::uint64_t hash = fnv1a_64(std::string_view(b).substr(0, b.size() - kEndSection));
    std::memcpy(b.data() + b.size() - 8, &hash, sizeof hash);
    const std::string file = path("forged.pfck");
    write_bytes(file, b);
    return refusal(file, config, kSceneHash);
  };
  EXPECT_NE(forged(x_at, -7.26887e+252).find("disk 1 lies outside the pipe"), std::string::npos);
  EXPECT_NE(forged(x_at, std::numeric_limits<double>::quiet_NaN()).find("not finite"),
            std::string::npos);
  EXPECT_NE(forged(radius_at, 1e9).find("disk 1 is not the scene's"), std::string::npos);
}

TEST_F(CheckpointTest, FailedWriteNamesTheFileAndKeepsThePreviousCheckpoint) {
  Simulation sim(contact_row_scene());
  CheckpointMeta meta;
  meta.scene_hash = kSceneHash;

  const std::string nowhere = path("no_such_folder/run.pfck");
  try {
    write_checkpoint(nowhere, sim, meta);
    ADD_FAILURE() << "writing into a missing folder did not throw";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find(nowhere), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("No such file or directory"), std::string::npos)
        << e.what();
  }

  const std::string file = path("run.pfck");
  write_checkpoint(file, sim, meta);
  const std::string previous = read_bytes(file);
  advance(sim, 2);

  // A full disk mid-write: a 4 KiB file-size limit makes write() fail with EFBIG after the
  // first block, like ENOSPC (SIGXFSZ ignored so the failure comes back as an error).
  struct rlimit saved {};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
  const auto old_handler = ::signal(SIGXFSZ, SIG_IGN);
  struct rlimit small = saved;
  small.rlim_cur = 4096;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  std::string message;
  try {
    write_checkpoint(file, sim, meta);
  } catch (const CheckpointError& e) {
    message = e.what();
  }
  ::setrlimit(RLIMIT_FSIZE, &saved);
  ::signal(SIGXFSZ, old_handler);
  EXPECT_NE(message.find("cannot write checkpoint " + file), std::string::npos) << message;
  EXPECT_NE(message.find("File too large"), std::string::npos) << message;
  EXPECT_EQ(read_bytes(file), previous) << "the previous checkpoint was damaged";
  EXPECT_FALSE(fs::exists(file + ".tmp")) << "the partial temporary file was left behind";

  // A rename that fails (the target is a non-empty folder): the temporary file goes too.
  const std::string blocked = path("blocked.pfck");
  fs::create_directories(fs::path(blocked) / "inside");
  try {
    write_checkpoint(blocked, sim, meta);
    ADD_FAILURE() << "renaming over a folder did not throw";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot rename " + blocked + ".tmp"), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(blocked + ".tmp"));

  // The previous checkpoint still restores.
  Simulation resumed(contact_row_scene());
  CheckpointMeta expected;
  expected.scene_hash = kSceneHash;
  EXPECT_NO_THROW(restore_checkpoint(file, resumed, expected));
}

}  // namespace
}  // namespace pf::sim
