// Checkpoints of the 3D pipe (geometry: pipe3d): the whole run state of a
// PipeSimulation in the container of checkpoint_container.hpp, restored bit for
// bit; the whole pipe is in one file, written by rank 0, so a run may resume on
// another number of ranks.
#pragma once

#include <cstdint>
#include <string>

#include "engine/sim/checkpoint.hpp"
#include "engine/sim/pipe_simulation.hpp"

namespace pf::sim {

// Layout (little-endian, doubles as their bit patterns), after "PF3D" u32 version:
//   "META"  str scene_hash | i64 step_count | f64 time_s | i32 nx | i32 n (cells along y and z)
//   "APPL"  the application blob (raw bytes)
//   "FLUI"  f64 body acceleration x, y, z | i32 precision (lbm::PopulationPrecision:
//           0 float64, 1 float32) | u64 count | count x f64 populations of the whole pipe
//           as stored (population i of cell (x, j, k) at i nx n^2 + (k n + j) nx + x;
//           under float32 f_i - w_i, each a float widened exactly)
//   "DRIV"  f64 drive_integral | f64 drive_acceleration | f64 last_bulk_velocity
//   "WALL"  u64 count | count x f64: the near-wall model's radial-bin mean
//           velocities (count 0 with fluid.wall_model: none)
//   "SPHR"  (only with spheres) f64 dem_time_s | i32 dem_substeps | u64 n | n x sphere
//           (i32 id | f64 position[3], velocity[3], orientation w x y z, omega[3], radius,
//           mass, inertia, hydro_force[3], hydro_torque[3], contact_force[3],
//           contact_torque[3]) | u64 h | h x contact (i32 first id | i32 second id |
//           f64 tangential spring[3] | f64 rolling spring torque[3]) | u64 l | l x load
//           (f64 force[3] | f64 torque[3], lattice units)
//   "SALT", "STAT"  the saltation records and velocity statistics (diagnostics_sections.hpp)
//   "END "  the container's checksum.
// Version 2 added "WALL", version 3 "SPHR", "SALT" and "STAT", version 4 the precision.
inline constexpr std::uint32_t kPipeCheckpointFormatVersion = 4;

// Collective: every rank calls it, rank 0 gathers the slabs and writes the file
// (meta's scene_hash and application are used; see write_checkpoint()).
void write_pipe_checkpoint(const std::string& path, PipeSimulation& simulation,
                           const CheckpointMeta& meta);

// Header, META and APPL, the whole file read so that the checksum is verified.
CheckpointMeta read_pipe_checkpoint_meta(const std::string& path);

// Every rank reads and verifies the file and restores its slab; refuses a
// foreign scene hash, another lattice or other spheres than the scene's
// (CheckpointError, the simulation unchanged). Returns the file's meta.
CheckpointMeta restore_pipe_checkpoint(const std::string& path, PipeSimulation& simulation,
                                       const CheckpointMeta& expected);

}  // namespace pf::sim
