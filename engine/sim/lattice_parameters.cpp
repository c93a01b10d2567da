// SI -> lattice parameters (see lattice_parameters.hpp).
#include "engine/sim/lattice_parameters.hpp"

namespace pf::sim {

lbm::CollisionParameters collision_parameters(const SimulationConfig& c, const UnitConverter& u) {
  lbm::CollisionParameters p;
  p.op = c.fluid.collision;
  p.tau0 = 3.0 * u.viscosity_to_lattice(c.fluid.viscosity_m2_s) + 0.5;
  p.smagorinsky_constant = c.fluid.smagorinsky_constant;
  return p;
}

lbm::DriveParameters drive_parameters(const DriveConfig& d, const UnitConverter& u) {
  lbm::DriveParameters p;
  p.mode = d.mode;
  p.acceleration = u.acceleration_to_lattice(d.acceleration_m_s2);
  p.target_bulk_velocity = u.velocity_to_lattice(d.target_bulk_velocity_m_s);
  p.response_steps = u.time_to_lattice(d.response_time_s);
  return p;
}

double initial_centreline_velocity(const InitialFlowConfig& flow, const UnitConverter& units,
                                   double bulk_ratio) {
  const double v = units.velocity_to_lattice(flow.velocity_m_s);
  return flow.velocity_is_bulk ? v / bulk_ratio : v;
}

}  // namespace pf::sim
