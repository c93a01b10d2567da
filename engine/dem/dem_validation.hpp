// Start-up checks of a DEM setup: every illegal parameter or initial disk, with how to fix it.
#pragma once

#include <algorithm>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "engine/dem/disk.hpp"

namespace pf::dem {

struct DemParameters;

// Overlap, relative to the smaller radius, up to which two initial disks (or a disk and a
// wall) count as touching: rounding in placements and settled overlaps (m g / k_n ~ 1e-10 m,
// 2e-8 of a 5 mm radius) pass; disks placed into each other do not.
inline constexpr double kInitialOverlapTolerance = 1.0e-6;

// Problems of single disks or pairs listed one by one; the rest are counted in one last line.
inline constexpr std::size_t kMaxReportedDisks = 10;

// The checks the disk and sphere integrators share, on their weight, buoyancy and substep.
std::vector<std::string> validate_body_loads(bool gravity_finite, double fluid_density_kg_m3,
                                             double time_step_fraction);

// Minimum-image contacts (and the IMB's wrapped trace) hold while no body can reach two images
// of another, or its own: a periodic length must exceed twice the largest body's diameter.
// The problem for `kind` ("disk", "sphere") bodies, or none.
std::optional<std::string> periodic_length_problem(const char* kind, bool periodic, double length_m,
                                                   double largest_diameter_m);
// The same for bodies with a radius_m (disks, spheres).
template <class Body>
std::optional<std::string> periodic_length_problem(const char* kind, bool periodic, double length_m,
                                                   std::span<const Body> bodies) {
  double largest_diameter_m = 0.0;
  for (const Body& body : bodies)
    largest_diameter_m = std::max(largest_diameter_m, 2.0 * body.radius_m);
  return periodic_length_problem(kind, periodic, length_m, largest_diameter_m);
}

// How the start-up messages write a number and name a body ("disk 3 (index 2)").
std::string format_number(double value);
std::string body_name(const char* kind, int id, std::size_t index);

// O(N) in the number of disks (a cell list finds the overlapping pairs).
std::vector<std::string> validate_dem_setup(const DemParameters& parameters,
                                            std::span<const Disk> disks);

}  // namespace pf::dem
