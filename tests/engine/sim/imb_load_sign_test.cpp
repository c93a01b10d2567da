// Signs of the hydrodynamic load (docs/method.md section 5: papers differ in the
// sign convention of the momentum-exchange sum; physics decides).
// References: a fixed obstacle in a stream is pushed downstream (drag acts
// along the flow); a cylinder spinning counter-clockwise in fluid at rest
// feels a clockwise viscous torque, -4 pi mu a^2 Omega per unit length in an
// unbounded fluid (Lamb, Hydrodynamics, art. 334a) -- here the sign only, in a
// periodic box. Tolerances: strict sign, and the symmetric cases' cross terms
// below 1e-6 of the main term (round-off).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "engine/imb/imb_coupling.hpp"
#include "engine/lbm/fluid_solver.hpp"
#include "tests/engine/sim/sim_test_configs.hpp"

namespace pf::sim {
namespace {

TEST(ImbLoadSign, FixedDiskIsPushedDownstream) {
  // Channel between walls, driven along +x, a fixed disk on the centre line.
  for (imb::Weighting w : {imb::Weighting::kNobleTorczynski, imb::Weighting::kSolidFraction}) {
    SimulationConfig c = testing::viscous_box(96, 48, lbm::BoundaryY::kWalls);
    c.initial_flow.velocity_m_s = 0.3;
    c.drive.mode = lbm::DriveMode::kConstant;
    c.drive.acceleration_m_s2 = 20.0;
    c.particles.fixed = true;
    c.particles.density_kg_m3 = 2650;
    c.particles.disks = {{0.040, 0.024, 0.012, 0.0, 0.0}};  // y = D / 2: symmetric
    c.coupling.weighting = w;
    Simulation sim(c);
    for (int s = 0; s < 500; ++s) sim.step();
    const imb::BodyLoad& l = sim.last_loads().at(0);
    const UnitConverter& u = sim.units();
    std::printf("weighting %d: fixed disk load fx = %.4e N, fy = %.2e N, torque = %.2e N m\n",
                static_cast<int>(w), u.force_to_si(l.fx), u.force_to_si(l.fy), u.torque_to_si(l.torque));
    EXPECT_GT(l.fx, 0.0) << "drag must point downstream (+x)";
    EXPECT_LT(std::abs(l.fy), 1e-6 * l.fx) << "no lift on the centre line";
    EXPECT_LT(std::abs(l.torque), 1e-6 * l.fx * 12) << "no torque on the centre line";
    // The disk is held: it has not moved.
    EXPECT_EQ(sim.particles()->disks()[0].velocity_m_s.norm(), 0.0);
  }
}

// A disk of radius a spinning at omega (rad/step, counter-clockwise) in a
// periodic box of fluid at rest; the load after `steps`.
imb::BodyLoad spinning_disk_load(imb::SolidVelocity solid_velocity, double omega, int steps) {
  lbm::CollisionParameters p;
  p.tau0 = 0.8;
  const int n = 64;
  lbm::FluidSolver fluid(n, n, p, lbm::BoundaryY::kPeriodic);
  const std::size_t cells = static_cast<std::size_t>(n) * n;
  std::vector<double> rho(cells, 1.0), zero(cells, 0.0);
  fluid.initialize_equilibrium(rho, zero, zero);
  imb::ImbParameters ip;
  ip.solid_velocity = solid_velocity;
  imb::ImbCoupling imb(n, n, ip, lbm::BoundaryY::kPeriodic);
  const std::vector<imb::SolidBody> body = {{32.3, 31.7, 0, 0, omega, 8.0}};
  imb.map(body, fluid);
  std::vector<imb::BodyLoad> loads;
  for (int s = 0; s < steps; ++s) {
    fluid.stream_collide();
    imb.collide(fluid, body, loads);
    fluid.finish_step();
  }
  return loads.at(0);
}

TEST(ImbLoadSign, CounterClockwiseSpinFeelsClockwiseTorque) {
  const double omega = 2e-4;  // rim speed 1.6e-3 lattice
  const imb::BodyLoad spun = spinning_disk_load(imb::SolidVelocity::kWithRotation, omega, 2000);
  const double nu = (0.8 - 0.5) / 3.0, a = 8.0;
  const double unbounded = -4.0 * std::numbers::pi * nu * a * a * omega;  // rho = 1
  std::printf("spinning disk, u_s with rotation: torque %.4e (unbounded Stokes -4 pi mu a^2 Omega = "
              "%.4e), force (%.1e, %.1e)\n",
              spun.torque, unbounded, spun.fx, spun.fy);
  EXPECT_LT(spun.torque, 0.0) << "a counter-clockwise spin must feel a clockwise torque";
  EXPECT_LT(std::hypot(spun.fx, spun.fy), 1e-2 * std::abs(spun.torque) / a)
      << "a spinning disk feels (almost) no net force";
  // The study's choice u_s = centre velocity ignores the spin: the fluid
  // stays at rest and the load vanishes.
  const imb::BodyLoad centre = spinning_disk_load(imb::SolidVelocity::kCentre, omega, 200);
  EXPECT_LT(std::abs(centre.torque), 1e-12);
}

}  // namespace
}  // namespace pf::sim
