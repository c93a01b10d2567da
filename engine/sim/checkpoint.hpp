// Checkpoint files: the whole run state of a Simulation in a versioned, checksummed binary
// format, written atomically (temporary file, fsync, rename) and restored bit for bit.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

#include "engine/sim/checkpoint_container.hpp"
#include "engine/sim/simulation.hpp"

namespace pf::sim {

// The format this pipeflow writes and the only one it reads. Bump it whenever the layout or
// the meaning of a field changes (a new Disk field, a new section, ...). Version 4 added "TRCE" and
// "BEDS".
//
// Layout (little-endian; doubles as their IEEE-754 bit patterns, so restores are exact):
//   "PFCK"  u32 format_version
//   sections, each  char[4] tag | u64 length | length bytes:
//     "META"  str scene_hash | i64 step_count | f64 time_s | i32 nx | i32 ny |
//             u64 particle_count
//     "APPL"  the application blob (raw bytes)
//     "FLUI"  i32 nx | i32 ny | i32 precision (0 float64, 1 float32) |
//             f64 body_acceleration_x, _y | u64 n | n x f64 stored populations
//             (FluidSolver::stored_populations: under float32, f_i - w_i, each a float32)
//     "DRIV"  f64 drive_integral | f64 drive_acceleration | f64 last_bulk_velocity
//     "PART"  (only with particles) f64 dem_time_s | i32 dem_substeps |
//             u64 n | n x disk (i32 id, f64 x, y, vx, vy, angle, omega, radius, thickness,
//                               mass, inertia, hydro fx, fy, hydro torque,
//                               contact fx, fy, contact torque) |
//             u64 n | n x history entry (i32 first_id, i32 second_id, f64 tangential spring,
//                                        f64 rolling spring torque) |
//             u64 n | n x load (f64 fx, fy, torque)
//     "SALT"  u64 n | n x record (i32 id, u8 saltated, i32 order, f64 first time, f64 max lift)
//     "STAT"  4 x (u64 n | n x f64): sum_vx, last_vx, times, swarm_vx
//     "TRCE"  (only with particles) u64 n | n x (f64 x, f64 y): where the IMB last traced each
//             disk, lattice units (ImbCoupling::traced_positions)
//     "BEDS"  (only for a bed layout) f64 settling_time_s | f64 max_speed_m_s | u8 at_rest
//     "END "  length 8: u64 FNV-1a 64 of every byte before this section's tag; nothing after
//   (the container of checkpoint_container.hpp, shared with the 3D pipe's).
//   str = u64 length | bytes.
inline constexpr std::uint32_t kCheckpointFormatVersion = 4;

// What a checkpoint says about itself, besides the engine state.
struct CheckpointMeta {
  // Set by the caller for write_checkpoint(); compared by restore_checkpoint().
  std::string scene_hash;   // the caller's identity of the scene, e.g. hash_hex(fnv1a_64(text))
  std::string application;  // opaque to the engine (the app's output-schedule state)
  // Filled from the file by read_checkpoint_meta() and restore_checkpoint();
  // write_checkpoint() takes them from the Simulation instead.
  std::uint32_t format_version = kCheckpointFormatVersion;
  long step_count = 0;
  double time_s = 0;
  int nx = 0;
  int ny = 0;
  std::size_t particle_count = 0;
};

// Writes path + ".tmp", flushes and fsyncs it, renames it over path and fsyncs the folder: a
// crash at any moment leaves either the previous checkpoint or the new one. Only scene_hash and
// application are taken from meta. Throws CheckpointError naming the file and the errno text
// (disk full included); the temporary file is removed and a previous checkpoint is untouched.
void write_checkpoint(const std::string& path, const Simulation& simulation,
                      const CheckpointMeta& meta);

// Header, META and APPL of a checkpoint; the whole file is read so that the checksum is
// verified. Throws CheckpointError for a missing, foreign (magic), other-version, truncated or
// corrupt file.
CheckpointMeta read_checkpoint_meta(const std::string& path);

// Reads and verifies the whole file, then refuses a checkpoint whose scene hash is not
// expected.scene_hash (nothing else of expected is used) or whose lattice or particle count
// differs from the simulation's, and otherwise restores its state into the simulation (built
// from the same configuration) so that stepping on is bit-identical to the uninterrupted run.
// Throws CheckpointError and leaves the simulation unchanged on any refusal. Returns the file's
// meta, application blob included.
CheckpointMeta restore_checkpoint(const std::string& path, Simulation& simulation,
                                  const CheckpointMeta& expected);

}  // namespace pf::sim
