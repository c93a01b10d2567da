// Hagen-Poiseuille flow in the round pipe of PipeFluidSolver, driven by a body
// force g along the axis. Reference: u(r) = g (R^2 - r^2) / (4 nu) (Hagen 1839,
// Poiseuille 1840; e.g. White, Viscous Fluid Flow, section 3-3). The flow is
// the same in every cross-section, so one cell along the axis suffices.
#pragma once

#include <cmath>
#include <vector>

#include "engine/lbm/pipe_fluid_solver.hpp"

namespace pf::lbm::testing {

struct PoiseuilleResult {
  double l2_error = 0;  // relative L2 error of u_x over the fluid cells
  int steps = 0;
};

inline PoiseuilleResult pipe_poiseuille(CollisionOperator op, double tau, double diameter,
                                        WallRule wall = WallRule::kInterpolated,
                                        PopulationPrecision precision = PopulationPrecision::kFloat64) {
  PipeLatticeParameters lattice;
  lattice.nx = 1;
  lattice.diameter = diameter;
  lattice.wall = wall;
  lattice.precision = precision;
  CollisionParameters collision;
  collision.op = op;
  collision.tau0 = tau;
  PipeFluidSolver solver(lattice, collision);
  const std::size_t cells = solver.cells();
  std::vector<double> rho(cells, 1.0), zero(cells, 0.0);
  solver.initialize_equilibrium(rho, zero, zero, zero);
  const double nu = (tau - 0.5) / 3.0, radius = 0.5 * diameter, u_max = 0.02;
  const double g = 4.0 * nu * u_max / (radius * radius);
  solver.set_body_acceleration({g, 0, 0});
  // The slowest mode decays as exp(-j0^2 nu t / R^2), j0 = 2.405: 4 R^2 / nu
  // steps leave e^-23 (1e-10) of the start-up transient, far below the error measured.
  const int steps = static_cast<int>(4.0 * radius * radius / nu);
  for (int s = 0; s < steps; ++s) solver.step();
  PipeMacroscopic m;
  solver.compute_macroscopic(m);
  const PipeCrossSection& section = solver.cross_section();
  double err2 = 0, ref2 = 0;
  for (int k = 0; k < section.n; ++k) {
    for (int j = 0; j < section.n; ++j) {
      if (!solver.is_fluid(j, k)) continue;
      const double r = section.radial_distance(j, k);
      const double exact = g * (radius * radius - r * r) / (4.0 * nu);
      const double u = m.ux[solver.index(0, j, k)];
      err2 += (u - exact) * (u - exact);
      ref2 += exact * exact;
    }
  }
  return {std::sqrt(err2 / ref2), steps};
}

}  // namespace pf::lbm::testing
