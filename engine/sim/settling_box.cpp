// The closed settling box's time loop (see settling_box.hpp).
#include "engine/sim/settling_box.hpp"

#include <stdexcept>
#include <string>
#include <utility>

#include "engine/dem/sphere_validation.hpp"
#include "engine/sim/sphere_lattice_exchange.hpp"

namespace pf::sim {

namespace {

lbm::PipeLatticeParameters box_lattice(const SettlingBoxConfig& c) {
  if (c.width_cells < 1 || c.height_cells < 1)
    throw std::invalid_argument("SettlingBox: the box needs at least one fluid cell each way");
  lbm::PipeLatticeParameters p;
  p.nx = c.height_cells;
  p.boundary = lbm::CrossSectionBoundary::kSquareDuct;
  p.box_cells = c.width_cells;
  p.closed_ends = true;
  return p;
}

lbm::CollisionParameters box_collision(const SettlingBoxConfig& c, const UnitConverter& units) {
  lbm::CollisionParameters p;
  p.op = c.collision;
  p.tau0 = 3.0 * units.viscosity_to_lattice(c.viscosity_m2_s) + 0.5;
  return p;
}

dem::SphereDemParameters box_dem(const SettlingBoxConfig& c) {
  const SettlingBoxWalls walls = settling_box_walls(c);
  dem::SphereDemParameters p;
  p.contact = c.contact;
  p.domain.length_m = walls.top_m;
  p.domain.periodic_x = false;  // the bottom and the top at x = 0 and x = L
  p.domain.round_wall = false;
  using Eigen::Vector3d;
  p.domain.planes = {{Vector3d(0, walls.side_low_m, 0), Vector3d::UnitY()},
                     {Vector3d(0, walls.side_high_m, 0), -Vector3d::UnitY()},
                     {Vector3d(0, 0, walls.side_low_m), Vector3d::UnitZ()},
                     {Vector3d(0, 0, walls.side_high_m), -Vector3d::UnitZ()}};
  p.gravity_m_s2 = {-c.gravity_m_s2, 0.0, 0.0};
  p.fluid_density_kg_m3 = c.fluid_density_kg_m3;
  p.time_step_fraction = c.time_step_fraction;
  return p;
}

dem::SphereSystem checked_spheres(const SettlingBoxConfig& c, std::vector<dem::Sphere> spheres) {
  const dem::SphereDemParameters parameters = box_dem(c);
  if (const auto problems = dem::validate_sphere_setup(parameters, spheres); !problems.empty()) {
    std::string message = "SettlingBox: " + problems.front();
    for (std::size_t k = 1; k < problems.size(); ++k) message += "; " + problems[k];
    throw std::invalid_argument(message);
  }
  return dem::SphereSystem(parameters, std::move(spheres));
}

}  // namespace

SettlingBoxWalls settling_box_walls(const SettlingBoxConfig& c) {
  return {0.0, c.height_cells * c.dx_m, c.dx_m, (c.width_cells + 1) * c.dx_m};
}

SettlingBox::SettlingBox(const SettlingBoxConfig& config, std::vector<dem::Sphere> spheres)
    : units_(config.dx_m, config.dt_s, config.fluid_density_kg_m3, config.dx_m),
      fluid_(box_lattice(config), box_collision(config, units_)),
      spheres_(checked_spheres(config, std::move(spheres))),
      coupling_(fluid_, config.coupling) {
  const std::size_t cells = fluid_.cells();
  std::vector<double> rho(cells, 1.0), zero(cells, 0.0);
  fluid_.initialize_equilibrium(rho, zero, zero, zero);
}

void SettlingBox::step() {
  solid_spheres(spheres_.spheres(), units_, solids_);
  coupling_.map(solids_);
  totals_ = coupling_.step(fluid_, solids_, loads_);
  hand_loads_to_dem(loads_, units_, spheres_);
  spheres_.advance(units_.dt_s());
  ++step_count_;
}

}  // namespace pf::sim
