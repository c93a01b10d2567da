// PipeSimulation (engine/sim/pipe_simulation.hpp): the bulk-velocity pump
// holds its target in the round pipe. Reference: the PI controller of
// body_force_drive.hpp has no steady-state error, so after many closed-loop
// time constants the bulk velocity is the target within 1%; and the pump's
// steady acceleration balances the wall friction of the laminar flow it holds,
// a = 32 nu U / D^2 (Hagen-Poiseuille), within 5% (the flow started from a
// power-law profile and has not fully become a parabola).
#include <gtest/gtest.h>

#include "engine/sim/pipe_simulation.hpp"

namespace pf::sim {
namespace {

TEST(PipeSimulation, PumpHoldsTheBulkVelocity) {
  SimulationConfig c;
  c.geometry = Geometry::kPipe3d;
  c.pipe.length_m = 0.004;
  c.pipe.diameter_m = 0.012;  // 12 cells across at dx = 1 mm
  c.lattice.dx_m = 1e-3;
  c.lattice.dt_s = 0.01;  // nu = 1e-5 m^2/s: nu_lattice = 0.1, tau0 = 0.8
  c.fluid.viscosity_m2_s = 1e-5;
  c.fluid.smagorinsky_constant = 0;
  c.fluid.wall_model = lbm::WallModel::kNone;
  c.initial_flow.velocity_m_s = 0.002;  // 0.02 lattice units
  c.initial_flow.velocity_is_bulk = true;
  c.initial_flow.perturbation = 0;
  c.drive.mode = lbm::DriveMode::kBulkVelocity;
  c.drive.target_bulk_velocity_m_s = 0.002;
  // 20 steps. The wall friction relaxes U in R^2 / (5.78 nu) = 62 steps; with a
  // loop time T the integral's slow root takes about T^2 (1/62 + 2/T) steps (40
  // here, 1000 at T = 200), so 2000 steps are some 50 of them.
  c.drive.response_time_s = 0.2;
  PipeSimulation simulation(c);
  for (int s = 0; s < 2000; ++s) simulation.step();
  const FlowSample sample = simulation.sample();
  EXPECT_NEAR(sample.bulk_velocity_m_s / 0.002, 1.0, 0.01);
  const double poiseuille = 32.0 * 1e-5 * 0.002 / (0.012 * 0.012);
  EXPECT_NEAR(sample.drive_acceleration_m_s2 / poiseuille, 1.0, 0.05);
}

}  // namespace
}  // namespace pf::sim
