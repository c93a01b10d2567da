// A small pumped, perturbed 3D pipe with the LES on, for the decomposition and
// checkpoint tests: 8 cells across at dx = 1 mm, tau0 = 0.8.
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

}  // namespace pf::testing
