// The checkpoint sections of the particle diagnostics that the 2D run's
// checkpoint (checkpoint.hpp) and the 3D pipe's (pipe_checkpoint.hpp) share:
// the saltation records and the velocity statistics' accumulators.
//   "SALT"  u64 count | count x (i32 id | u8 saltated | i32 order | f64 first_saltation_time_s
//           | f64 max_lift_m)
//   "STAT"  four f64 arrays (u64 count each): sum_vx, final_vx, times, swarm_vx
#pragma once

#include <string>
#include <vector>

#include "engine/diag/particle_statistics.hpp"
#include "engine/diag/saltation_tracker.hpp"
#include "engine/sim/checkpoint_container.hpp"

namespace pf::sim::checkpoint_io {

constexpr Tag kSaltationTag = {'S', 'A', 'L', 'T'};
constexpr Tag kStatisticsTag = {'S', 'T', 'A', 'T'};

std::string saltation_section(const std::vector<diag::SaltationRecord>& records);
std::vector<diag::SaltationRecord> parse_saltation(Cursor& c);

std::string statistics_section(const diag::ParticleStatistics& statistics);
diag::ParticleStatistics parse_statistics(Cursor& c);

}  // namespace pf::sim::checkpoint_io
