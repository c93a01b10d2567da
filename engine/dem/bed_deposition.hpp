// A bed of disks rained onto the pipe bottom, each rolling down until gravity holds it: on the
// floor, or cradled between two disks below it (the sequential deposition of Visscher &
// Bolsterli 1972, in 2D). Every disk of the result is statically stable under gravity and
// touches its supports, so the short DEM settling that follows (bed_settling.hpp) only loads
// the contacts; it does not have to build the pile.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "engine/dem/disk.hpp"
#include "engine/dem/domain.hpp"

namespace pf::dem {

enum class SizeDistribution { kUniform, kLogNormal };

struct BedSizes {
  SizeDistribution distribution = SizeDistribution::kUniform;
  double min_diameter_m = 0.006;
  double max_diameter_m = 0.010;
  // kLogNormal: ln d is normal with mean ln(median) and deviation ln(geometric_std), truncated
  // to [min_diameter_m, max_diameter_m] by redrawing.
  double median_diameter_m = 0.008;
  double geometric_std = 1.2;
};

// How much bed: exactly one of count, bed_height_m and solid_fraction is used, in that order.
struct BedDeposit {
  int count = 0;
  // Fill: disks are rained until no further disk comes to rest with its top below this height
  // (a run of misses as long as the pipe holds disks across, see bed_deposition.cpp).
  std::optional<double> bed_height_m;
  // Disks are drawn until their total area reaches this fraction of the pipe's L x D.
  std::optional<double> solid_fraction;
  BedSizes sizes;
  double density_kg_m3 = 2650.0;
  double thickness_m = kDefaultSlabThickness_m;
  std::uint64_t seed = 1;
  // Keep a disk only where every disk it loads, down to the floor, can still be held by its
  // cradle with Coulomb friction cradle_friction (support_network.hpp); otherwise drop it again
  // elsewhere, up to 100 times, and keep it at the lowest of those spots if it fits in none.
  // false: each disk is checked on its own supports only (frictionless), and leaning columns
  // may topple when the DEM settles. The run sets cradle_friction to the contacts' mu.
  bool stable_network = true;
  double cradle_friction = 0.8;
};

// Ids 1..N in deposition order, velocities zero. Deterministic for a seed. Throws
// std::runtime_error when a disk would rest above the pipe (the bed does not fit).
std::vector<Disk> deposit_bed(const BedDeposit& bed, const Domain& domain);

}  // namespace pf::dem
