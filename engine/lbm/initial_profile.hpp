// Initial fluid states: the power-law (Nikuradse) pipe profile with an
// optional seeded perturbation (docs/method.md sections 3 and 6).
#pragma once

#include <cstdint>

#include "engine/lbm/fluid_solver.hpp"

namespace pf::lbm {

struct PowerLawProfile {
  double centreline_velocity = 0;  // U_max, lattice units
  double exponent = 4.6;           // n in u = U_max (y_w / R)^(1/n)
  double perturbation = 0;         // amplitude of the uniform noise on u and v, as a fraction of U_max
  std::uint64_t seed = 1;
  // Rows at rest below the profile (a deposited bed): the power law spans the free section
  // between row floor_rows and the top wall, as a channel of ny - floor_rows rows.
  int floor_rows = 0;
};

// Bulk (channel-mean) over centreline velocity of the power law across the
// 2D mid-plane: mean of (y/R)^(1/n) over [0, R] = n / (n + 1).
double power_law_bulk_ratio(double exponent);

// u(y) at the cell centres y = j + 1/2 of an ny-cell channel whose walls sit
// half a cell outside the first and last rows (half-way bounce-back); 0 below floor_rows.
double power_law_velocity(const PowerLawProfile& profile, int ny, int j);

// Fills rho = 1 and the profile (plus noise) into `fields`, for FluidSolver::initialize_equilibrium.
void power_law_fields(const PowerLawProfile& profile, int nx, int ny, MacroscopicFields& fields);

}  // namespace pf::lbm
