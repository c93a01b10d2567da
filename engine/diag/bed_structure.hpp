// The structure of a bed of disks: its solid fraction against height, its surface and its
// porosity, from the exact areas of the disks' slices (no sampling).
#pragma once

#include <span>
#include <vector>

#include "engine/dem/disk.hpp"

namespace pf::diag {

// Area of the part of a disk of radius r centred at height centre_y that lies between the
// heights low and high (low <= high).
double disk_area_between(double centre_y_m, double radius_m, double low_m, double high_m);

// Solid (area) fraction of the pipe's length L in `bins` equal layers from 0 to height_m.
std::vector<double> solid_fraction_profile(std::span<const dem::Disk> disks, double length_m,
                                           double height_m, int bins);

struct BedStructure {
  // Highest layer whose solid fraction is at least half the bed's, where the bed's is the mean
  // over the lower half of the deposit (below half the highest disk top).
  double surface_height_m = 0.0;
  double porosity = 1.0;  // 1 - solid fraction between the floor and the surface
};

// Layers of layer_m (a quarter of the smallest diameter resolves the surface well).
BedStructure bed_structure(std::span<const dem::Disk> disks, double length_m, double height_m,
                           double layer_m);

}  // namespace pf::diag
