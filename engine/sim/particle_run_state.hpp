// What a run's particles carry across a checkpoint beyond their configuration,
// the same for the 2D run's disks (SimulationState) and the 3D pipe's spheres
// (PipeSimulationState): the bodies whole, their contact springs, the DEM's
// clock, the last fluid loads and the diagnostics' memory.
#pragma once

#include <string>
#include <vector>

#include "engine/dem/contact_history.hpp"
#include "engine/dem/disk.hpp"
#include "engine/dem/sphere.hpp"
#include "engine/diag/particle_statistics.hpp"
#include "engine/diag/saltation_tracker.hpp"
#include "engine/imb/imb_coupling.hpp"
#include "engine/imb/sphere_coupling.hpp"

namespace pf::sim {

template <class Body, class HistoryEntry, class Load>
struct ParticleRunState {
  std::vector<Body> bodies;  // only when the run has particles, sized as its own
  std::vector<HistoryEntry> contact_history;
  double dem_time_s = 0;
  int dem_substeps = 0;
  std::vector<Load> loads;  // last_loads(), lattice units; empty or one per body
  std::vector<diag::SaltationRecord> saltation;
  diag::ParticleStatistics statistics;

  // The problem with restoring this into a run of `count` bodies, or "" when there is none.
  std::string count_problem(std::size_t count, const std::string& bodies_name) const {
    if (bodies.size() != count)
      return std::to_string(bodies.size()) + " " + bodies_name + " for a run with " +
             std::to_string(count);
    if (!loads.empty() && loads.size() != count)
      return std::to_string(loads.size()) + " loads for a run with " + std::to_string(count) + " " +
             bodies_name;
    return "";
  }
};

using DiskRunState = ParticleRunState<dem::Disk, dem::ContactHistoryEntry, imb::BodyLoad>;
using SphereRunState =
    ParticleRunState<dem::Sphere, dem::SphereContactHistoryEntry, imb::SphereLoad>;

}  // namespace pf::sim
