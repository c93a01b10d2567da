// The power-law (Nikuradse) profile in the round pipe, u = U_max (1 - r/R)^(1/n),
// with the seeded perturbation of the 2D initial state (initial_profile.hpp,
// docs/method.md sections 6 and 9).
#pragma once

#include "engine/lbm/initial_profile.hpp"
#include "engine/lbm/pipe_fluid_solver.hpp"

namespace pf::lbm {

// Bulk (area-mean) over centreline velocity of the power law over the circle:
// 2 int_0^1 (1 - s)^(1/n) s ds = 2 n^2 / ((n + 1)(2n + 1)).
double pipe_power_law_bulk_ratio(double exponent);

// u_x(r) at radial distance r of a pipe of radius R; 0 at and beyond the wall.
double pipe_power_law_velocity(const PowerLawProfile& profile, double radius, double r);

// rho = 1 and the profile plus uniform noise of amplitude perturbation U_max on
// u, v and w in every fluid cell of `solver`'s slab (zero in the solid), for
// PipeFluidSolver::initialize_equilibrium.
void pipe_power_law_fields(const PowerLawProfile& profile, const PipeFluidSolver& solver,
                           PipeMacroscopic& fields);

}  // namespace pf::lbm
