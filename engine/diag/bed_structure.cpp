// Solid fraction, surface and porosity of a bed (see bed_structure.hpp).
#include "engine/diag/bed_structure.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace pf::diag {

namespace {
// Area of a disk of radius r below the chord at height h above its centre (-r <= h <= r).
double area_below_chord(double h_m, double r_m) {
  const double t = std::clamp(h_m / r_m, -1.0, 1.0);
  return r_m * r_m * (std::asin(t) + t * std::sqrt(1.0 - t * t) + 0.5 * std::numbers::pi);
}
}  // namespace

double disk_area_between(double centre_y_m, double radius_m, double low_m, double high_m) {
  return area_below_chord(high_m - centre_y_m, radius_m) -
         area_below_chord(low_m - centre_y_m, radius_m);
}

std::vector<double> solid_fraction_profile(std::span<const dem::Disk> disks, double length_m,
                                           double height_m, int bins) {
  std::vector<double> fraction(static_cast<std::size_t>(bins), 0.0);
  const double layer_m = height_m / bins;
  for (const dem::Disk& d : disks) {
    const double y = d.position_m.y();
    const int first = std::max(0, static_cast<int>((y - d.radius_m) / layer_m));
    const int last = std::min(bins - 1, static_cast<int>((y + d.radius_m) / layer_m));
    for (int k = first; k <= last; ++k)
      fraction[k] += disk_area_between(y, d.radius_m, k * layer_m, (k + 1) * layer_m);
  }
  for (double& f : fraction) f /= length_m * layer_m;
  return fraction;
}

BedStructure bed_structure(std::span<const dem::Disk> disks, double length_m, double height_m,
                           double layer_m) {
  BedStructure bed;
  if (disks.empty()) return bed;
  const int bins = std::max(1, static_cast<int>(std::ceil(height_m / layer_m)));
  const double layer = height_m / bins;
  const std::vector<double> fraction = solid_fraction_profile(disks, length_m, height_m, bins);
  double top_m = 0.0;
  for (const dem::Disk& d : disks) top_m = std::max(top_m, d.position_m.y() + d.radius_m);
  const int lower = std::max(1, static_cast<int>(0.5 * top_m / layer));
  double bed_fraction = 0.0;
  for (int k = 0; k < lower; ++k) bed_fraction += fraction[k] / lower;
  int surface = 0;
  for (int k = 0; k < bins; ++k) {
    if (fraction[k] >= 0.5 * bed_fraction) surface = k + 1;
  }
  bed.surface_height_m = surface * layer;
  double solid = 0.0;
  for (int k = 0; k < surface; ++k) solid += fraction[k];
  bed.porosity = surface > 0 ? 1.0 - solid / surface : 1.0;
  return bed;
}

}  // namespace pf::diag
