// DEM substep cost (see dem_benchmark.hpp).
#include "engine/perf/dem_benchmark.hpp"

#include <chrono>
#include <cmath>
#include <vector>

#include "engine/dem/placement.hpp"
#include "engine/perf/fluid_benchmark.hpp"

namespace pf::perf {

dem::DemSystem settled_bed(int count) {
  const double r = 0.006;
  dem::DemParameters parameters;
  std::vector<dem::Disk> disks;
  if (count <= 5) {
    dem::BedRow row;
    row.count = count;
    row.radius_m = r;
    disks = dem::place_row_on_bottom(row);
  } else {
    const int layers = 4;
    const int columns = (count + layers - 1) / layers;
    const double pitch = 2.0 * r;
    parameters.domain.length_m = columns * pitch;
    int id = 1;
    for (int layer = 0; layer < layers && id <= count; ++layer) {
      for (int column = 0; column < columns && id <= count; ++column) {
        dem::Disk disk = dem::make_disk(id++, r, 2650.0);
        disk.position_m = {(column + 0.5 * (layer % 2)) * pitch,
                           r + layer * pitch * std::sqrt(3.0) / 2.0};
        disks.push_back(disk);
      }
    }
  }
  dem::DemSystem system(parameters, disks);
  const double dt_s = system.stable_time_step_s();
  for (int step = 0; step < 2000; ++step) system.step(dt_s);
  return system;
}

DemThroughput measure_dem(int count, double min_seconds) {
  dem::DemSystem system = settled_bed(count);
  const double dt_s = system.stable_time_step_s();
  DemThroughput t;
  t.disks = count;
  const double cpu_start = thread_cpu_seconds();
  const auto start = std::chrono::steady_clock::now();
  double seconds = 0;
  do {
    for (int k = 0; k < 100; ++k) system.step(dt_s);
    t.substeps += 100;
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  } while (seconds < min_seconds);
  t.contacts = system.contacts().size();
  t.ns_per_substep = 1e9 * seconds / t.substeps;
  t.ns_per_disk_substep = t.ns_per_substep / count;
  t.cpu_ns_per_disk_substep = 1e9 * (thread_cpu_seconds() - cpu_start) / t.substeps / count;
  return t;
}

}  // namespace pf::perf
