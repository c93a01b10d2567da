// The short DEM settling of a deposited bed under gravity in still fluid (buoyant weight, no
// drag): the pile is already stable (bed_deposition.hpp), so this loads its contacts and lets
// the dashpots and a local damping take out the motion that loading starts, until every disk is
// at rest.
#pragma once

#include <span>
#include <vector>

#include "engine/dem/contact_history.hpp"
#include "engine/dem/dem_system.hpp"
#include "engine/dem/disk.hpp"

namespace pf::dem {

struct SettlingOptions {
  double rest_speed_m_s = 1e-6;   // at rest: no disk faster than this
  // Give up after this much DEM time. The cap only guards against a bed that never rests, and
  // settling costs the DEM alone.
  double max_time_s = 1.0;
  double check_interval_s = 1e-4; // speeds are checked this often
  // Cundall's local damping while settling (DemSystem::set_local_damping); the flow starts
  // undamped. 0.7, as in PFC's quasi-static default, was the fastest or within 10% of the
  // fastest to rest of alpha in {0, 0.1, 0.2, 0.4, 0.7, 0.9} for 300 and 3000 beads of 6-10 mm
  // at k = 7.5e5 and 2e7 N/m, and its beds stayed below 5e-6 m/s through 20 ms of undamped DEM
  // (tests/engine/dem/bed_settling_test.cpp; 300 beads at 7.5e5 N/m: 26.9 ms undamped, 1.5 ms).
  double local_damping = 0.7;
};

// Everything the run needs to start from the settled bed bit for bit: disks with their contact
// forces and the tangential spring history (DemSystem::restore).
struct SettledBed {
  std::vector<Disk> disks;
  std::vector<ContactHistoryEntry> history;
  double settling_time_s = 0.0;
  double max_speed_m_s = 0.0;  // at the end; above rest_speed_m_s when max_time_s ran out
  bool at_rest = false;
};

SettledBed settle_bed(const DemParameters& parameters, std::vector<Disk> disks,
                      const SettlingOptions& options = {});

// The fastest disk's speed, counting the rim speed |omega| r of its spin.
double max_disk_speed_m_s(std::span<const Disk> disks);

}  // namespace pf::dem
