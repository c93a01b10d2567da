// DEM substep cost for `pipeflow bench` and bench/dem_bench: settled beds of equal disks.
#pragma once

#include "engine/dem/dem_system.hpp"

namespace pf::perf {

// A bed of equal 6 mm disks (d = 12 mm): up to 5 the study's touching row on the bottom
// wall, more hexagonally stacked four layers deep in a channel whose length grows with N
// (the same density per disk, so a cost linear in N shows as a constant time per disk).
// Settled for 2000 substeps.
dem::DemSystem settled_bed(int count);

struct DemThroughput {
  int disks = 0;
  std::size_t contacts = 0;
  long substeps = 0;
  double ns_per_substep = 0;
  double ns_per_disk_substep = 0;
  double cpu_ns_per_disk_substep = 0;  // CPU time of the calling thread
};

// Substeps of the settled bed for at least min_seconds, serial.
DemThroughput measure_dem(int count, double min_seconds);

}  // namespace pf::perf
