// DEM settling of a deposited bed (see bed_settling.hpp).
#include "engine/dem/bed_settling.hpp"

#include <algorithm>
#include <cmath>

namespace pf::dem {

double max_disk_speed_m_s(std::span<const Disk> disks) {
  double fastest = 0.0;
  for (const Disk& d : disks) {
    fastest = std::max({fastest, d.velocity_m_s.norm(), std::abs(d.omega_rad_s) * d.radius_m});
  }
  return fastest;
}

SettledBed settle_bed(const DemParameters& parameters, std::vector<Disk> disks,
                      const SettlingOptions& options) {
  DemSystem dem(parameters, std::move(disks));
  dem.set_local_damping(options.local_damping);
  SettledBed settled;
  // At least one interval: the deposit starts at zero speed with unloaded contacts, which is
  // not rest.
  do {
    dem.advance(options.check_interval_s);
    settled.max_speed_m_s = max_disk_speed_m_s(dem.disks());
  } while (settled.max_speed_m_s > options.rest_speed_m_s && dem.time_s() < options.max_time_s);
  settled.at_rest = settled.max_speed_m_s <= options.rest_speed_m_s;
  settled.settling_time_s = dem.time_s();
  settled.disks.assign(dem.disks().begin(), dem.disks().end());
  const auto entries = dem.history().entries();
  settled.history.assign(entries.begin(), entries.end());
  return settled;
}

}  // namespace pf::dem
