// Start-up checks of the 3D DEM parameters and the initial spheres.
#include "engine/dem/sphere_validation.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "engine/dem/cell_list.hpp"
#include "engine/dem/dem_validation.hpp"
#include "engine/dem/sphere_system.hpp"

namespace pf::dem {

namespace {

std::string sphere_name(const Sphere& sphere, std::size_t index) {
  return body_name("sphere", sphere.id, index);
}

std::string format(double value) { return format_number(value); }

}  // namespace

std::vector<std::string> validate_sphere_setup(const SphereDemParameters& parameters,
                                               std::span<const Sphere> spheres) {
  std::vector<std::string> problems = parameters.contact.validate();
  const PipeDomain& domain = parameters.domain;
  if (!(domain.length_m > 0.0) || !(domain.radius_m > 0.0)) {
    problems.push_back("the pipe's length and radius must be positive (got L = " +
                       format(domain.length_m) + " m, R = " + format(domain.radius_m) + " m)");
  }
  for (std::size_t k = 0; k < domain.planes.size(); ++k) {
    const PlaneWall& plane = domain.planes[k];
    if (!plane.point_m.allFinite() || !(std::abs(plane.inward_normal.norm() - 1.0) < 1e-12)) {
      problems.push_back("plane wall " + std::to_string(k) +
                         ": its point must be finite and its inward normal a unit vector");
    }
  }
  for (std::string& problem :
       validate_body_loads(parameters.gravity_m_s2.allFinite(), parameters.fluid_density_kg_m3,
                           parameters.time_step_fraction)) {
    problems.push_back(std::move(problem));
  }

  std::size_t sphere_problems = 0;
  const auto report = [&](const std::string& message) {
    if (++sphere_problems <= kMaxReportedDisks) problems.push_back(message);
  };
  bool usable = true;
  std::vector<int> ids;
  for (std::size_t i = 0; i < spheres.size(); ++i) {
    const Sphere& sphere = spheres[i];
    ids.push_back(sphere.id);
    if (sphere.id < 0)
      report(sphere_name(sphere, i) + ": ids must be >= 0 (negative ids name walls)");
    if (!(sphere.radius_m > 0.0) || !(sphere.mass_kg > 0.0) || !(sphere.inertia_kg_m2 > 0.0)) {
      report(sphere_name(sphere, i) + ": radius, mass and inertia must be positive (radius " +
             format(sphere.radius_m) + " m, mass " + format(sphere.mass_kg) +
             " kg); build spheres with make_sphere()");
      usable = false;
      continue;
    }
    if (!sphere.position_m.allFinite() || !sphere.velocity_m_s.allFinite() ||
        !sphere.omega_rad_s.allFinite()) {
      report(sphere_name(sphere, i) + ": position, velocity and spin must be finite");
      usable = false;
      continue;
    }
    const Eigen::Vector3d& x = sphere.position_m;
    const double slack_m = kInitialOverlapTolerance * sphere.radius_m;
    const double off_axis_m =
        std::hypot(x.y() - domain.axis_yz_m.x(), x.z() - domain.axis_yz_m.y());
    if (domain.round_wall && off_axis_m + sphere.radius_m > domain.radius_m + slack_m) {
      report(sphere_name(sphere, i) + " is " + format(off_axis_m) +
             " m from the axis with radius " + format(sphere.radius_m) +
             " m: it cuts the pipe wall; its centre must lie within R - r = " +
             format(domain.radius_m - sphere.radius_m) + " m of the axis");
    }
    if (!domain.periodic_x && (x.x() - sphere.radius_m < -slack_m ||
                               x.x() + sphere.radius_m > domain.length_m + slack_m)) {
      report(sphere_name(sphere, i) + " at x = " + format(x.x()) +
             " m cuts an end wall of the closed pipe: its centre must lie in [r, L - r] = [" +
             format(sphere.radius_m) + ", " + format(domain.length_m - sphere.radius_m) + "] m");
    } else if (x.x() < 0.0 || x.x() >= domain.length_m) {
      report(sphere_name(sphere, i) + " at x = " + format(x.x()) + " m is outside the pipe's [0, " +
             format(domain.length_m) + ") m" +
             (domain.periodic_x ? "; wrap it into the period" : ""));
    }
    for (std::size_t k = 0; k < domain.planes.size(); ++k) {
      const PlaneWall& plane = domain.planes[k];
      if ((x - plane.point_m).dot(plane.inward_normal) < sphere.radius_m - slack_m) {
        report(sphere_name(sphere, i) + " cuts plane wall " + std::to_string(k) +
               ": its centre must lie at least r = " + format(sphere.radius_m) +
               " m on the wall's inner side");
      }
    }
  }
  if (usable) {
    if (auto problem =
            periodic_length_problem("sphere", domain.periodic_x, domain.length_m, spheres))
      problems.push_back(std::move(*problem));
  }
  std::sort(ids.begin(), ids.end());
  if (std::adjacent_find(ids.begin(), ids.end()) != ids.end()) {
    problems.push_back("sphere ids must be unique: they key the contact history");
  }
  if (usable && domain.length_m > 0.0 && domain.radius_m > 0.0) {
    SphereCellList cells;
    for (const IndexPair& pair : cells.find_pairs(spheres, domain)) {
      const Sphere& a = spheres[pair.first];
      const Sphere& b = spheres[pair.second];
      Eigen::Vector3d d = b.position_m - a.position_m;
      if (domain.periodic_x) d.x() = minimum_image(d.x(), domain.length_m);
      const double overlap_m = a.radius_m + b.radius_m - d.norm();
      if (overlap_m > kInitialOverlapTolerance * std::min(a.radius_m, b.radius_m)) {
        report(sphere_name(a, pair.first) + " and " + sphere_name(b, pair.second) + " overlap by " +
               format(overlap_m) + " m at the start; move them apart (touching is allowed)");
      }
    }
  }
  if (sphere_problems > kMaxReportedDisks) {
    problems.push_back("and " + std::to_string(sphere_problems - kMaxReportedDisks) +
                       " more problems with single spheres or pairs like those above");
  }
  return problems;
}

}  // namespace pf::dem
