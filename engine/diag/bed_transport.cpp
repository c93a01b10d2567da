// Bed transport diagnostics (see bed_transport.hpp).
#include "engine/diag/bed_transport.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace pf::diag {

TransportRate transport_rate(std::span<const dem::Disk> disks, double length_m) {
  TransportRate rate;
  for (const dem::Disk& d : disks) {
    const double vx = d.velocity_m_s.x();
    rate.beads_per_s += vx / length_m;
    rate.kg_per_s += d.mass_kg * vx / length_m;
    rate.area_m2_s += std::numbers::pi * d.radius_m * d.radius_m * vx / length_m;
  }
  return rate;
}

std::vector<VelocityLayer> bed_velocity_profile(std::span<const dem::Disk> disks, double height_m,
                                                double layer_m) {
  const int layers = std::max(1, static_cast<int>(std::ceil(height_m / layer_m)));
  std::vector<VelocityLayer> all(static_cast<std::size_t>(layers));
  for (int k = 0; k < layers; ++k) {
    all[k].bottom_m = k * layer_m;
    all[k].top_m = std::min(height_m, (k + 1) * layer_m);
  }
  for (const dem::Disk& d : disks) {
    const int k = std::clamp(static_cast<int>(d.position_m.y() / layer_m), 0, layers - 1);
    ++all[k].disks;
    all[k].mean_vx_m_s += d.velocity_m_s.x();
  }
  std::vector<VelocityLayer> filled;
  for (VelocityLayer& layer : all) {
    if (layer.disks == 0) continue;
    layer.mean_vx_m_s /= layer.disks;
    filled.push_back(layer);
  }
  return filled;
}

double saltating_fraction(const dem::DemSystem& dem, double surface_height_m) {
  const std::span<const dem::Disk> disks = dem.disks();
  if (disks.empty()) return 0.0;
  std::vector<char> touching(disks.size(), 0);
  for (const dem::ContactRecord& c : dem.contacts()) {
    touching[c.first_index] = 1;
    if (c.second_index >= 0) touching[c.second_index] = 1;
  }
  int flying = 0;
  for (std::size_t i = 0; i < disks.size(); ++i) {
    if (!touching[i] && disks[i].position_m.y() - disks[i].radius_m > surface_height_m) ++flying;
  }
  return static_cast<double>(flying) / static_cast<double>(disks.size());
}

double shields_number(double bed_shear_Pa, double particle_density_kg_m3,
                      double fluid_density_kg_m3, double gravity_m_s2, double diameter_m) {
  return bed_shear_Pa /
         ((particle_density_kg_m3 - fluid_density_kg_m3) * gravity_m_s2 * diameter_m);
}

double bed_shear_Pa(double pressure_gradient_Pa_m, double pipe_height_m, double surface_height_m,
                    double top_wall_shear_Pa) {
  return -pressure_gradient_Pa_m * (pipe_height_m - surface_height_m) - top_wall_shear_Pa;
}

}  // namespace pf::diag
