// The spheres of a pipe3d run (see pipe_spheres.hpp).
#include "engine/sim/pipe_spheres.hpp"

#include <cmath>

#include "engine/dem/placement.hpp"
#include "engine/dem/sphere_validation.hpp"
#include "engine/lbm/round_pipe_wall.hpp"
#include "engine/sim/simulation.hpp"

namespace pf::sim {

dem::PipeDomain pipe_dem_domain(const SimulationConfig& config) {
  const double dx = config.lattice.dx_m;
  const lbm::PipeCrossSection section = lbm::round_pipe_cross_section(config.pipe.diameter_m / dx);
  dem::PipeDomain domain;
  domain.length_m = lattice_cells(config.pipe.length_m, dx) * dx;
  domain.radius_m = section.radius * dx;
  domain.axis_yz_m = {section.centre * dx, section.centre * dx};
  // The 3D lattice is periodic along the axis (validate_spheres refuses end walls).
  domain.periodic_x = true;
  return domain;
}

dem::SphereDemParameters sphere_dem_parameters(const SimulationConfig& config) {
  dem::SphereDemParameters p;
  p.contact = config.particles.contact;
  p.domain = pipe_dem_domain(config);
  p.gravity_m_s2 = {config.gravity_m_s2[0], config.gravity_m_s2[1], 0.0};
  p.fluid_density_kg_m3 = config.fluid.density_kg_m3;
  p.time_step_fraction = config.particles.time_step_fraction;
  return p;
}

double pipe_bottom_y_m(const SimulationConfig& config) {
  const dem::PipeDomain domain = pipe_dem_domain(config);
  return domain.axis_yz_m.x() - domain.radius_m;
}

std::vector<dem::Sphere> initial_spheres(const SimulationConfig& config) {
  const ParticlesConfig& p = config.particles;
  const double bottom_m = pipe_bottom_y_m(config);
  const double mid_plane_z_m = pipe_dem_domain(config).axis_yz_m.y();
  std::vector<dem::Sphere> spheres;
  if (p.layout == ParticleLayout::kBedRow || p.layout == ParticleLayout::kFeed) {
    if (!has_particles(config)) return {};
    // The 2D row's placement gives the axial positions and ids.
    for (const dem::Disk& disk : dem::place_row_on_bottom(bed_row(config))) {
      dem::Sphere s = dem::make_sphere(disk.id, disk.radius_m, p.density_kg_m3);
      s.position_m = {disk.position_m.x(), bottom_m + disk.radius_m, mid_plane_z_m};
      spheres.push_back(s);
    }
    return spheres;
  }
  if (p.layout != ParticleLayout::kExplicit) return {};
  int id = 1;
  for (const DiskSpec& spec : p.disks) {
    dem::Sphere s = dem::make_sphere(id++, 0.5 * spec.diameter_m, p.density_kg_m3);
    s.position_m = {spec.x_m, bottom_m + spec.y_m, mid_plane_z_m + spec.z_m};
    s.velocity_m_s = {spec.vx_m_s, spec.vy_m_s, spec.vz_m_s};
    spheres.push_back(s);
  }
  return spheres;
}

std::vector<std::string> validate_spheres(const SimulationConfig& config) {
  const ParticlesConfig& p = config.particles;
  if (!has_particles(config)) return {};
  std::vector<std::string> problems;
  if (config.pipe.ends != PipeEnds::kPeriodic)
    problems.push_back("geometry pipe3d is periodic along the axis: expected pipe.ends: periodic");
  if (p.layout == ParticleLayout::kBed)
    problems.push_back("particles.layout: bed is 2D only; in pipe3d use bed_row or list");
  if (config.coupling.remap_distance != 0.0)
    problems.push_back(
        "coupling.remap_distance_cells is 2D only (the disks' map); in pipe3d "
        "leave it out: every sphere is mapped where it is");
  if (const auto message = row_too_long(config)) problems.push_back(*message);
  if (!problems.empty()) return problems;
  const std::vector<dem::Sphere> spheres = initial_spheres(config);
  return dem::validate_sphere_setup(sphere_dem_parameters(config), spheres);
}

}  // namespace pf::sim
