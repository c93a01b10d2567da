// The DEM <-> lattice hand-over of the 3D spheres (see sphere_lattice_exchange.hpp).
#include "engine/sim/sphere_lattice_exchange.hpp"

namespace pf::sim {

void solid_spheres(std::span<const dem::Sphere> spheres, const UnitConverter& units,
                   std::vector<imb::SolidSphere>& out) {
  out.resize(spheres.size());
  const auto to_lattice = [](const Eigen::Vector3d& v, double scale) {
    return imb::Vec3{v.x() * scale, v.y() * scale, v.z() * scale};
  };
  const double per_cell = 1.0 / units.dx_m();
  const double per_lattice_velocity = units.velocity_to_lattice(1.0);
  for (std::size_t k = 0; k < spheres.size(); ++k) {
    const dem::Sphere& s = spheres[k];
    out[k] = {to_lattice(s.position_m, per_cell), to_lattice(s.velocity_m_s, per_lattice_velocity),
              to_lattice(s.omega_rad_s, units.dt_s()),  // rad per step
              units.length_to_lattice(s.radius_m)};
  }
}

void hand_loads_to_dem(std::span<const imb::SphereLoad> loads, const UnitConverter& units,
                       dem::SphereSystem& spheres) {
  for (std::size_t k = 0; k < loads.size(); ++k) {
    const imb::SphereLoad& l = loads[k];
    const Eigen::Vector3d force(units.force_to_si(l.force[0]), units.force_to_si(l.force[1]),
                                units.force_to_si(l.force[2]));
    const Eigen::Vector3d torque(units.torque_to_si(l.torque[0]), units.torque_to_si(l.torque[1]),
                                 units.torque_to_si(l.torque[2]));
    spheres.set_hydrodynamic_load(k, force, torque);
  }
}

}  // namespace pf::sim
