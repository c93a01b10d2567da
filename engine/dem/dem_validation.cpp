// Start-up checks of the DEM parameters and the initial disks.
#include "engine/dem/dem_validation.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "engine/dem/cell_list.hpp"
#include "engine/dem/dem_system.hpp"

namespace pf::dem {

std::string format_number(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

std::string body_name(const char* kind, int id, std::size_t index) {
  std::ostringstream name;
  name << kind << " " << id << " (index " << index << ")";
  return name.str();
}

std::optional<std::string> periodic_length_problem(const char* kind, bool periodic, double length_m,
                                                   double largest_diameter_m) {
  if (!periodic || length_m > 2.0 * largest_diameter_m) return std::nullopt;
  return std::string("the periodic domain of length ") + format_number(length_m) +
         " m is not longer than two diameters of its largest " + kind + " (" +
         format_number(largest_diameter_m) + " m): a " + kind +
         " would touch two images of a neighbour, or its own; the length must exceed " +
         format_number(2.0 * largest_diameter_m) + " m";
}

std::vector<std::string> validate_body_loads(bool gravity_finite, double fluid_density_kg_m3,
                                             double time_step_fraction) {
  std::vector<std::string> problems;
  if (!gravity_finite) problems.push_back("gravity_m_s2 must be finite");
  if (!(fluid_density_kg_m3 >= 0.0)) {
    problems.push_back("fluid_density_kg_m3 must be >= 0 (got " +
                       format_number(fluid_density_kg_m3) + "); use 0 for a dry DEM");
  }
  if (!(time_step_fraction > 0.0 && time_step_fraction <= 0.2)) {
    problems.push_back("time_step_fraction must lie in (0, 0.2] of the contact period (got " +
                       format_number(time_step_fraction) +
                       "); Verlet needs < 0.64 and restitution accuracy ~0.05");
  }
  return problems;
}

namespace {

std::string disk_name(const Disk& disk, std::size_t index) {
  return body_name("disk", disk.id, index);
}

std::string format(double value) { return format_number(value); }

}  // namespace

std::vector<std::string> validate_dem_setup(const DemParameters& parameters,
                                            std::span<const Disk> disks) {
  std::vector<std::string> problems = parameters.contact.validate();
  const Domain& domain = parameters.domain;
  if (!(domain.length_m > 0.0) || !(domain.height_m > 0.0)) {
    problems.push_back("domain.length_m and domain.height_m must be positive (got " +
                       format(domain.length_m) + " x " + format(domain.height_m) + " m)");
  }
  for (std::string& problem :
       validate_body_loads(parameters.gravity_m_s2.allFinite(), parameters.fluid_density_kg_m3,
                           parameters.time_step_fraction)) {
    problems.push_back(std::move(problem));
  }

  // Per-disk problems beyond the first kMaxReportedDisks are counted, not listed: a scene of a
  // million misplaced disks gets a screenful, not a million lines.
  std::size_t disk_problems = 0;
  const auto report = [&](const std::string& message) {
    if (++disk_problems <= kMaxReportedDisks) problems.push_back(message);
  };
  bool disks_usable = true;
  // Disks outside the domain are clamped into its edge cells by the cell list; many of them
  // there would make the overlap search quadratic, so only the disks inside are searched (a
  // copy of them only when some are outside).
  std::vector<std::size_t> inside;
  std::vector<int> ids;
  ids.reserve(disks.size());
  for (std::size_t i = 0; i < disks.size(); ++i) {
    const Disk& disk = disks[i];
    ids.push_back(disk.id);
    if (disk.id < 0) report(disk_name(disk, i) + ": ids must be >= 0 (negative ids name walls)");
    if (!(disk.radius_m > 0.0) || !(disk.mass_kg > 0.0) || !(disk.inertia_kg_m2 > 0.0) ||
        !(disk.thickness_m > 0.0)) {
      report(disk_name(disk, i) +
             ": radius, thickness, mass and inertia must be positive (radius " +
             format(disk.radius_m) + " m, mass " + format(disk.mass_kg) +
             " kg); build disks with make_disk()");
      disks_usable = false;
      continue;
    }
    if (!disk.position_m.allFinite() || !disk.velocity_m_s.allFinite() ||
        !std::isfinite(disk.omega_rad_s)) {
      report(disk_name(disk, i) + ": position, velocity and spin must be finite");
      disks_usable = false;
      continue;
    }
    bool in_domain = true;
    const double y_m = disk.position_m.y();
    const double slack_m = kInitialOverlapTolerance * disk.radius_m;
    if (y_m - disk.radius_m < -slack_m || y_m + disk.radius_m > domain.height_m + slack_m) {
      report(disk_name(disk, i) + " at y = " + format(y_m) + " m with radius " +
             format(disk.radius_m) + " m is outside the pipe: its centre must lie in [r, " +
             "D - r] = [" + format(disk.radius_m) + ", " + format(domain.height_m - disk.radius_m) +
             "] m");
      in_domain = false;
    }
    const double x_m = disk.position_m.x();
    if (!domain.periodic_x &&
        (x_m - disk.radius_m < -slack_m || x_m + disk.radius_m > domain.length_m + slack_m)) {
      report(disk_name(disk, i) + " at x = " + format(x_m) + " m with radius " +
             format(disk.radius_m) + " m cuts an end wall of the closed box: its " +
             "centre must lie in [r, L - r] = [" + format(disk.radius_m) + ", " +
             format(domain.length_m - disk.radius_m) + "] m");
      in_domain = false;
    } else if (x_m < 0.0 || x_m >= domain.length_m) {
      report(disk_name(disk, i) + " at x = " + format(x_m) + " m is outside the domain [0, " +
             format(domain.length_m) + ") m" +
             (domain.periodic_x ? "; wrap it into the period" : ""));
      in_domain = false;
    }
    if (in_domain) inside.push_back(i);
  }
  if (disks_usable) {
    if (auto problem = periodic_length_problem("disk", domain.periodic_x, domain.length_m, disks))
      problems.push_back(std::move(*problem));
  }
  std::sort(ids.begin(), ids.end());
  if (std::adjacent_find(ids.begin(), ids.end()) != ids.end()) {
    problems.push_back("disk ids must be unique: they key the contact history");
  }

  if (disks_usable && domain.length_m > 0.0 && domain.height_m > 0.0) {
    std::vector<Disk> inside_copy;
    if (inside.size() < disks.size()) {
      for (const std::size_t i : inside) inside_copy.push_back(disks[i]);
    }
    const std::span<const Disk> searched =
        inside.size() < disks.size() ? std::span<const Disk>(inside_copy) : disks;
    CellList cells;
    for (const IndexPair& pair : cells.find_pairs(searched, domain)) {
      const Disk& a = searched[pair.first];
      const Disk& b = searched[pair.second];
      Eigen::Vector2d d = b.position_m - a.position_m;
      if (domain.periodic_x) d.x() = minimum_image(d.x(), domain.length_m);
      const double overlap_m = a.radius_m + b.radius_m - d.norm();
      if (overlap_m > kInitialOverlapTolerance * std::min(a.radius_m, b.radius_m)) {
        report(disk_name(a, inside[pair.first]) + " and " + disk_name(b, inside[pair.second]) +
               " overlap by " + format(overlap_m) +
               " m at the start; move them apart (touching is allowed)");
      }
    }
  }
  if (disk_problems > kMaxReportedDisks) {
    problems.push_back("and " + std::to_string(disk_problems - kMaxReportedDisks) +
                       " more problems with single disks or pairs like those above");
  }
  return problems;
}

}  // namespace pf::dem
