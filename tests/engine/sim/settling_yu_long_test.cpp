// A disk settling at moderate Reynolds number in a long channel, W / d = 4: the Newtonian case
// of Yu, Phan-Thien, Fan & Tanner (2002), "Viscoelastic mobility problem of a system of
// particles", J. Non-Newtonian Fluid Mech. 104, 87-124, used again by Wachs (2009), "A
// DEM-DLM/FD method for direct numerical simulation of particulate flows: sedimentation of
// polygonal isometric particles in a Newtonian fluid with collisions", Comput. Fluids 38,
// 1608-1628.
//
// Case: d = 0.25 cm, W = 1 cm, rho_s / rho_f = 1.5, nu = 0.01 cm^2/s, g = 9.81 m/s^2, i.e.
// Galileo number G = sqrt((rho_s/rho_f - 1) g d^3) / nu = 276.8; reference terminal Reynolds
// number Re_t = U d / nu = 259.5 and drag coefficient C_D = F / (rho_f U^2 d / 2) = 1.785.
// The search corpora at hand hold neither paper, so these two numbers come from the issue; they
// are consistent with each other and with G (the force balance (rho_s/rho_f - 1) g pi d^2 / 4 =
// C_D U^2 d / 2 gives C_D = 1.788 at Re_t = 259.5, 0.2% off), which is what ties them to this
// case.
//
// Set-up (as the Faxen settling column, settling_column_slow_test): gravity along -x, the
// channel walls at y = 0 and y = W, periodic in x with the bulk-velocity drive holding the net
// flux at zero (a closed column far from its ends). The drive's uniform body force is the mean
// pressure gradient without its push on the disk; C_D adds it back (rho_f g_d pi d^2 / 4, below
// 1% of the weight here). The disk starts at rest on the axis; 120 d / U of settling, the last
// 40 averaged (the speed still oscillates by 6-8% peak to peak with the shedding wake).
//
// Tolerances: at the finest run, d = 24 cells and L = 32 W, Re_t within 5% of 259.5 and C_D
// within 10% of 1.785 (C_D ~ 1 / U^2 doubles the error); the period must not matter, L = 16 W
// and 32 W within 3% at d = 16; the mean lateral offset below 0.1 d. Measured (regularized
// BGK, no LES, lattice speed 0.06, tau 0.511 at d = 16 and 0.517 at d = 24, with_rotation):
//   d = 16: L = 8 W 276.0, 16 W 249.3, 32 W 245.2 (C_D 2.008, -5.5% / +12.5%)
//   d = 24: L = 8 W 268.5, 16 W 259.7, 32 W 255.5 (C_D 1.850, -1.5% / +3.6%; offset 0.04 d)
// so 8 W is too short (the disk meets its own wake: +8-12%), 16 W is within 1.7% of 32 W.
// From d = 16 to 24 Re_t rises 4.2%: not yet grid-converged; a second-order extrapolation gives
// 263.7 (+1.6%). Plain BGK at d = 24, L = 8 W gave 278.3 (+3.7% over regularized) and the
// Smagorinsky model (C_s 0.14) at d = 16, L = 8 W 268.7 (-2.6%).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "tests/engine/sim/settling_history.hpp"
#include "tests/engine/sim/sim_test_configs.hpp"

namespace pf::sim {
namespace {

constexpr double kDiameter_m = 0.25e-2;
constexpr double kWidth_m = 1e-2;
constexpr double kNu_m2_s = 1e-6;
constexpr double kDensityRatio = 1.5;
constexpr double kReferenceRe = 259.5;
constexpr double kReferenceCd = 1.785;

// Regularized BGK without LES: at tau = 0.511-0.517 plain BGK is noisier (+4% on Re_t at
// d = 24, L = 8 W) and the Smagorinsky model's eddy viscosity is a model error of its own.
struct Column {
  int diameter_cells = 24;
  double period_widths = 32;    // L / W
  double lattice_speed = 0.06;  // the reference terminal speed in lattice units (sets dt)
  lbm::CollisionOperator collision = lbm::CollisionOperator::kRegularized;
  double smagorinsky_constant = 0;
  imb::SolidVelocity solid_velocity = imb::SolidVelocity::kWithRotation;
};

struct Terminal {
  double reynolds = 0;
  double drag_coefficient = 0;
  double lateral_offset_d = 0;  // mean |y - W/2| / d over the averaging window
  double speed_spread = 0;      // (max - min) / mean of the speed over the window
  double tau = 0;
  double seconds = 0;
};

Terminal settle(const Column& column) {
  const double dx = kDiameter_m / column.diameter_cells;
  const double u_ref = kReferenceRe * kNu_m2_s / kDiameter_m;
  SimulationConfig c = testing::viscous_box(0, 0, lbm::BoundaryY::kWalls);
  c.lattice.dx_m = dx;
  c.lattice.dt_s = column.lattice_speed * dx / u_ref;
  c.pipe.diameter_m = kWidth_m;
  c.pipe.length_m = column.period_widths * kWidth_m;
  c.fluid.viscosity_m2_s = kNu_m2_s;
  c.fluid.collision = column.collision;
  c.fluid.smagorinsky_constant = column.smagorinsky_constant;
  c.drive.mode = lbm::DriveMode::kBulkVelocity;
  c.drive.target_bulk_velocity_m_s = 0;
  c.drive.response_time_s = 150 * c.lattice.dt_s;
  c.particles.density_kg_m3 = kDensityRatio * c.fluid.density_kg_m3;
  c.particles.disks = {{0.5 * c.pipe.length_m, 0.5 * kWidth_m, kDiameter_m, 0.0, 0.0}};
  c.coupling.solid_velocity = column.solid_velocity;
  c.gravity_m_s2 = {-9.81, 0.0};

  const auto start = std::chrono::steady_clock::now();
  Simulation sim(c);
  // 120 d / U_ref of settling; the last 40 are averaged.
  const double duration_s = 120 * kDiameter_m / u_ref;
  const long steps = static_cast<long>(duration_s / c.lattice.dt_s);
  const auto history =
      testing::record_settling(sim, steps, 20, [](const auto&) { return false; });
  double speed = 0, load = 0, offset = 0, fastest = 0, slowest = 1e9;
  int n = 0;
  for (const testing::SettlingSample& s : history) {
    if (s.time_s < duration_s * 2.0 / 3.0) continue;
    speed += -s.vx_m_s;
    load += s.load_x_N + c.fluid.density_kg_m3 * sim.units().acceleration_to_si(s.drive_acceleration) *
                             std::numbers::pi * 0.25 * kDiameter_m * kDiameter_m *
                             c.lattice.thickness_m;
    offset += std::abs(s.y_m - 0.5 * kWidth_m);
    fastest = std::max(fastest, -s.vx_m_s);
    slowest = std::min(slowest, -s.vx_m_s);
    ++n;
  }
  speed /= n;
  load /= n;
  Terminal t;
  t.reynolds = speed * kDiameter_m / kNu_m2_s;
  t.drag_coefficient =
      load / (0.5 * c.fluid.density_kg_m3 * speed * speed * kDiameter_m * c.lattice.thickness_m);
  t.lateral_offset_d = offset / n / kDiameter_m;
  t.speed_spread = (fastest - slowest) / speed;
  t.tau = sim.fluid().collision().tau0;
  t.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("d = %d cells, L = %.0f W (%dx%d, tau %.4f, %s C_s %.2f): Re_t %.1f (%+.2f%% of "
              "%.1f), C_D %.3f (%+.2f%% of %.3f), speed spread %.2f%%, mean offset %.3f d, "
              "%.0f s wall\n",
              column.diameter_cells, column.period_widths, sim.nx(), sim.ny(), t.tau,
              column.collision == lbm::CollisionOperator::kBgk ? "BGK" : "regularized",
              column.smagorinsky_constant, t.reynolds, 100 * (t.reynolds / kReferenceRe - 1),
              kReferenceRe, t.drag_coefficient, 100 * (t.drag_coefficient / kReferenceCd - 1),
              kReferenceCd, 100 * t.speed_spread, t.lateral_offset_d, t.seconds);
  return t;
}

TEST(SettlingYu, TerminalReynoldsNumberAndDrag) {
  const Terminal short_period = settle({.diameter_cells = 16, .period_widths = 16});
  const Terminal coarse = settle({.diameter_cells = 16, .period_widths = 32});
  const Terminal fine = settle({.diameter_cells = 24, .period_widths = 32});
  EXPECT_NEAR(short_period.reynolds, coarse.reynolds, 0.03 * coarse.reynolds)
      << "a column of 16 W must already stand for the long channel";
  EXPECT_NEAR(fine.reynolds, kReferenceRe, 0.05 * kReferenceRe);
  EXPECT_NEAR(fine.drag_coefficient, kReferenceCd, 0.10 * kReferenceCd);
  EXPECT_LT(fine.lateral_offset_d, 0.1) << "the disk must stay near the axis";
}

}  // namespace
}  // namespace pf::sim
