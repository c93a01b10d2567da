// A 15 mm nylon sphere settling in silicone oil in a closed 100 x 100 x 160 mm
// box: the experiments E1-E4 of ten Cate, Nieuwstad, Derksen & Van den Akker
// (2002), "Particle imaging velocimetry experiments and lattice-Boltzmann
// simulations on a single sphere settling under gravity", Phys. Fluids 14,
// 4012-4025, Table I: d = 15 mm, rho_s = 1120 kg/m^3, and
//   E1: rho_f 970 kg/m^3, mu_f 373 mPa s, u_inf 0.038 m/s, Re 1.5
//   E2: rho_f 965,        mu_f 212,       u_inf 0.060,     Re 4.1
//   E3: rho_f 962,        mu_f 113,       u_inf 0.091,     Re 11.6
//   E4: rho_f 960,        mu_f  58,       u_inf 0.128,     Re 31.9
// (Re = rho_f u_inf d / mu_f). The paper itself is not in the search corpora;
// these values are as two independent re-simulations of it give them (the
// Palabos/LIGGGHTS example "sedimentingSphere" and the APES/Musubi case
// "SEDI_SPHERE", public repositories) and as a benchmark compilation quotes
// Table I; they agree with the numbers. What u_inf is: Abraham's
// (1970) drag law for an UNBOUNDED sphere, C_D = 24 / 9.06^2 (9.06 / sqrt(Re)
// + 1)^2, gives 0.0383, 0.0599, 0.0906, 0.1284 m/s for the four fluids, the
// table's u_inf to within 1% (the compilation, too, calls u_inf an
// unbounded-medium reference). The issue compares them with the largest
// settling velocity in the box, which this test does; docs/validation.md
// says what that comparison can and cannot show.
//
// Release: at rest, centred across the box, its lowest point 120 mm above the
// bottom (centre at 127.5 mm), as both re-simulations and Lethe's example
// "sedimentation-1-particle" place it (the issue reads the 120 mm as the
// centre's height; the other reading moves the start by d/2).
//
// Numerical parameters, chosen from the lattice's own limits and never from
// the ten Cate velocities: dx = 100 mm / width_cells (the box an integer
// number of cells each way: width_cells a multiple of 5); dt from a lattice
// velocity of 0.04 at the unbounded-fluid terminal velocity that the
// Schiller-Naumann drag law predicts (Clift, Grace & Weber 1978), which is
// above the confined one, so that u_lu stays below 0.05; where that gives tau
// above 1 (E1, the most viscous oil), tau = 1 and dt follows from it.
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "engine/sim/settling_box.hpp"

namespace pf::sim::testing {

struct TenCateCase {
  const char* name;
  double fluid_density_kg_m3;
  double viscosity_Pa_s;  // dynamic
  double u_reference_m_s;
  double reynolds;
};

inline constexpr TenCateCase kTenCate[] = {{"E1", 970, 0.373, 0.038, 1.5},
                                           {"E2", 965, 0.212, 0.060, 4.1},
                                           {"E3", 962, 0.113, 0.091, 11.6},
                                           {"E4", 960, 0.058, 0.128, 31.9}};

inline constexpr double kSphereDiameter_m = 15e-3;
inline constexpr double kSphereDensity_kg_m3 = 1120;
inline constexpr double kBoxWidth_m = 0.100;
inline constexpr double kBoxHeight_m = 0.160;
inline constexpr double kReleaseGap_m = 0.120;  // sphere bottom above the box bottom
inline constexpr double kGravity_m_s2 = 9.81;

// The unbounded terminal velocity under Schiller & Naumann's drag law
// C_D = 24 / Re (1 + 0.15 Re^0.687), by fixed-point iteration.
inline double schiller_naumann_terminal_velocity(const TenCateCase& c) {
  const double nu = c.viscosity_Pa_s / c.fluid_density_kg_m3;
  const double stokes = (kSphereDensity_kg_m3 - c.fluid_density_kg_m3) * kGravity_m_s2 *
                        kSphereDiameter_m * kSphereDiameter_m / (18.0 * c.viscosity_Pa_s);
  double u = stokes;
  for (int k = 0; k < 200; ++k) u = stokes / (1.0 + 0.15 * std::pow(u * kSphereDiameter_m / nu, 0.687));
  return u;
}

struct SettlingRun {
  double diameter_cells = 0;
  double tau = 0;
  double dt_s = 0;
  double u_max_m_s = 0;
  double time_of_max_s = 0;
  double gap_at_max_d = 0;      // sphere bottom above the box bottom at u_max, in d
  double u_max_lattice = 0;
  double lateral_drift_d = 0;   // largest distance of the centre from the box's axis
  double relative_mass_drift = 0;
  // The mean acceleration over the first 10 steps, over the start-up value of
  // an ideal fluid, (rho_s - rho_f) g / (rho_s + rho_f / 2) (added mass 1/2): a
  // diagnostic of the fluid the IMB carries inside the sphere (docs/validation.md).
  double start_acceleration_ratio = 0;
  double seconds = 0;           // wall time
  std::vector<double> time_s, gap_d, speed_m_s;  // the trajectory, every step
};

// Runs until the sphere has clearly passed its fastest (speed 1% below the
// largest) or is within 0.1 d of the bottom.
inline SettlingRun settle_ten_cate(const TenCateCase& c, int width_cells, double mach_target = 0.04) {
  const auto start = std::chrono::steady_clock::now();
  SettlingBoxConfig config;
  config.width_cells = width_cells;
  config.dx_m = kBoxWidth_m / width_cells;
  config.height_cells = static_cast<int>(std::lround(kBoxHeight_m / config.dx_m));
  config.fluid_density_kg_m3 = c.fluid_density_kg_m3;
  config.viscosity_m2_s = c.viscosity_Pa_s / c.fluid_density_kg_m3;
  config.gravity_m_s2 = kGravity_m_s2;
  const double dx = config.dx_m, nu = config.viscosity_m2_s;
  config.dt_s = mach_target * dx / schiller_naumann_terminal_velocity(c);
  if (0.5 + 3.0 * nu * config.dt_s / (dx * dx) > 1.0) config.dt_s = dx * dx / (6.0 * nu);

  const SettlingBoxWalls walls = settling_box_walls(config);
  const double r = 0.5 * kSphereDiameter_m;
  dem::Sphere sphere = dem::make_sphere(1, r, kSphereDensity_kg_m3);
  sphere.position_m = {walls.bottom_m + kReleaseGap_m + r, walls.centre_yz_m(), walls.centre_yz_m()};
  SettlingBox box(config, {sphere});

  SettlingRun run;
  run.diameter_cells = kSphereDiameter_m / dx;
  run.tau = box.fluid().collision().tau0;
  run.dt_s = config.dt_s;
  double mass0 = 0;
  const long max_steps = static_cast<long>(5.0 / config.dt_s);
  for (long s = 0; s < max_steps; ++s) {
    box.step();
    if (s == 0) mass0 = box.last_totals().mass;
    const dem::Sphere& p = box.spheres().spheres()[0];
    const double speed = -p.velocity_m_s.x();
    const double gap = (p.position_m.x() - r - walls.bottom_m) / kSphereDiameter_m;
    run.time_s.push_back(box.time_s());
    run.gap_d.push_back(gap);
    run.speed_m_s.push_back(speed);
    const double off_axis = std::hypot(p.position_m.y() - walls.centre_yz_m(), p.position_m.z() - walls.centre_yz_m());
    run.lateral_drift_d = std::max(run.lateral_drift_d, off_axis / kSphereDiameter_m);
    if (s == 9) {
      const double rho_s = kSphereDensity_kg_m3, rho_f = c.fluid_density_kg_m3;
      const double ideal = (rho_s - rho_f) * kGravity_m_s2 / (rho_s + 0.5 * rho_f);
      run.start_acceleration_ratio = speed / box.time_s() / ideal;
    }
    if (speed > run.u_max_m_s) {
      run.u_max_m_s = speed;
      run.time_of_max_s = box.time_s();
      run.gap_at_max_d = gap;
    }
    if (speed < 0.99 * run.u_max_m_s || gap < 0.1) break;
  }
  run.relative_mass_drift = std::abs(box.last_totals().mass / mass0 - 1.0);
  run.u_max_lattice = box.units().velocity_to_lattice(run.u_max_m_s);
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%s at d = %.1f cells (box %d x %d x %d, tau %.3f, dt %.3e s): u_max %.4f m/s = %.3f u_ref "
              "(u_ref %.3f) at t = %.2f s, gap %.2f d; u_lu %.4f, drift %.1e d, mass drift %.1e, start-up acceleration %.2f of the ideal fluid's, %zu steps, %.0f s\n",
              c.name, run.diameter_cells, width_cells, width_cells, config.height_cells, run.tau, run.dt_s,
              run.u_max_m_s, run.u_max_m_s / c.u_reference_m_s, c.u_reference_m_s, run.time_of_max_s,
              run.gap_at_max_d, run.u_max_lattice, run.lateral_drift_d, run.relative_mass_drift, run.start_acceleration_ratio,
              run.time_s.size(), run.seconds);
  std::fflush(stdout);
  return run;
}

}  // namespace pf::sim::testing
