// A small pumped, perturbed 3D pipe with the LES on, for the decomposition and
// checkpoint tests: 8 cells across at dx = 1 mm, tau0 = 0.8; and a wider one
// with spheres.
#pragma once

#include "engine/sim/simulation_config.hpp"

namespace pf::testing {

inline sim::SimulationConfig small_pumped_pipe(double length_m) {
  sim::SimulationConfig c;
  c.geometry = sim::Geometry::kPipe3d;
  c.pipe.length_m = length_m;  // planes = length / 1 mm
  c.pipe.diameter_m = 0.008;
  c.lattice.dx_m = 1e-3;
  c.lattice.dt_s = 0.01;  // nu_lattice = 0.1
  c.fluid.viscosity_m2_s = 1e-5;
  c.fluid.smagorinsky_constant = 0.1;
  c.fluid.wall_model = lbm::WallModel::kNone;
  c.initial_flow.velocity_m_s = 0.003;
  c.initial_flow.velocity_is_bulk = true;
  c.initial_flow.perturbation = 0.05;
  c.drive.mode = lbm::DriveMode::kBulkVelocity;
  c.drive.target_bulk_velocity_m_s = 0.002;
  c.drive.response_time_s = 0.2;
  return c;
}

// Spheres in a pumped pipe, 16 cells across, 24 along (cut between the two
// ranks' slabs): two side by side across the bottom, which the curved wall
// presses together (a pair contact and two wall contacts, springs loaded as
// one is pushed along), and one thrown up off the bottom, which saltates (the
// checkpoint and AA streaming tests).
inline sim::SimulationConfig pumped_pipe_with_spheres() {
  // The small pumped pipe's LES and pump, wider, at tau0 = 0.8 and with the near-wall model.
  sim::SimulationConfig c = small_pumped_pipe(0.024);
  c.pipe.diameter_m = 0.016;
  c.lattice.dt_s = 1e-3;
  c.fluid.viscosity_m2_s = 1e-4;
  c.fluid.wall_model = lbm::WallModel::kMixingLength;
  c.initial_flow.velocity_m_s = 0.02;
  c.drive.target_bulk_velocity_m_s = 0.02;
  c.drive.response_time_s = 0.05;
  c.particles.layout = sim::ParticleLayout::kExplicit;
  c.particles.contact.rolling_model = dem::RollingResistanceModel::elastic_plastic;
  c.particles.contact.rolling_friction = 0.1;
  const double d = 0.006;
  // Centres R - r = 5 mm from the axis, 3 mm either side of the mid-plane: 6 mm apart.
  c.particles.disks = {{0.006, 0.004, d, 0.01, 0, 0.003}, {0.006, 0.004, d, 0, 0, -0.003},
                       {0.016, 0.006, d, 0, 0.05, 0.001, 0.01}};
  return c;
}

}  // namespace pf::testing
