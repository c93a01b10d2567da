// Why the solid velocity must include the spin (docs/method.md section 5):
// a disk spinning at Omega in still fluid.
//
// Reference: a circular cylinder rotating in a viscous fluid drives the
// Stokes flow u_theta = Omega R^2 / r and feels the torque T = 4 pi mu R^2 Omega
// per unit length unbounded, 4 pi mu Omega R^2 R2^2 / (R2^2 - R^2) inside a
// fixed concentric cylinder of radius R2 (Batchelor, An Introduction to Fluid
// Dynamics, sec. 4.5). In a periodic square of side L = 8 R the neighbours
// spin the same way, so the flow between cells nearly cancels: the torque lies
// between the unbounded value and the annulus value for R2 = L/2 (x 1.067).
// Tolerance: -3% .. +12% of the unbounded value at R = 6 cells, tau = 0.8
// (the staircase/partial-cell radius error of the IMB is about 1%, 2% in T).
//
// With u_s = centre velocity the fluid never learns that the disk spins: the
// torque is exactly zero, so nothing would ever slow a spinning bead or set a
// disk in shear spinning at the rate of the fluid.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "engine/imb/imb_coupling.hpp"
#include "engine/lbm/fluid_solver.hpp"
#include "tests/engine/imb/quiescent_box.hpp"

namespace pf::imb {
namespace {

constexpr int kCells = 48;
constexpr double kRadius = 6.0;
constexpr double kOmega = 5e-4;  // rad/step: surface speed 3e-3, Re = 0.4

double torque_after(SolidVelocity solid_velocity, int steps) {
  lbm::FluidSolver fluid = testing::quiescent_periodic_square(kCells, 0.8);
  ImbParameters ip;
  ip.solid_velocity = solid_velocity;
  ImbCoupling imb(kCells, kCells, ip, lbm::BoundaryY::kPeriodic);
  const std::vector<SolidBody> body = {{0.5 * kCells + 0.2, 0.5 * kCells + 0.1, 0, 0, kOmega, kRadius}};
  imb.map(body, fluid);
  std::vector<BodyLoad> loads;
  for (int s = 0; s < steps; ++s) {
    fluid.stream_collide();
    imb.collide(fluid, body, loads);
    fluid.finish_step();
  }
  return loads[0].torque;
}

TEST(RotatingDisk, SpinDownTorqueMatchesTheRotatingCylinder) {
  const double nu = 0.1;
  const double unbounded = 4.0 * std::numbers::pi * nu * kRadius * kRadius * kOmega;  // rho = 1
  // Two viscous times L^2 / nu: the slowest mode has decayed by e^-79.
  const double torque = torque_after(SolidVelocity::kWithRotation, static_cast<int>(2 * kCells * kCells / nu));
  std::printf("torque %.4e, unbounded cylinder %.4e (ratio %.4f)\n", -torque, unbounded,
              -torque / unbounded);
  EXPECT_LT(torque, 0.0) << "the fluid must oppose the spin";
  EXPECT_GT(-torque / unbounded, 0.97);
  EXPECT_LT(-torque / unbounded, 1.12);
}

TEST(RotatingDisk, CentreVelocityNeverSeesTheSpin) {
  const double unbounded = 4.0 * std::numbers::pi * 0.1 * kRadius * kRadius * kOmega;
  EXPECT_NEAR(torque_after(SolidVelocity::kCentre, 2000) / unbounded, 0.0, 1e-12);
}

}  // namespace
}  // namespace pf::imb
