// The Noble-Torczynski solid collision term for one cell, for any lattice
// descriptor L of lattice_collision.hpp (docs/method.md section 5):
//   f_i' = (1 - B) f_fluid,i + B (f_i + Omega_s_i),
//   Omega_s_i = f_-i - f_i + f_eq_i(rho, u_s) - f_eq_-i(rho, u).
// The 2D fluid kernel blends the same term into its covered cells itself
// (lbm::CoveredCells, fluid_solver.cpp); the 3D coupling uses this one, and
// the 2D kernel's tests check against it.
#pragma once

#include "engine/lbm/lattice_collision.hpp"

namespace pf::imb {

// `collided` holds the fluid collision of the cell and is overwritten with the
// blend; `streamed` the populations that collision started from, rho and u
// their moments (u with the Guo half-force shift). Returns the momentum the
// solid term gave the fluid, B sum_i Omega_s_i c_i.
template <class L>
inline lbm::Vector<L::kD> blend_solid_term(double (&collided)[L::kQ], const double (&streamed)[L::kQ],
                                           double rho, const lbm::Vector<L::kD>& u,
                                           const lbm::Vector<L::kD>& solid_velocity, double weight) {
  lbm::Vector<L::kD> gained{};
#pragma GCC unroll 32
  for (int i = 0; i < L::kQ; ++i) {
    const int o = L::opposite(i);
    const double omega_s = streamed[o] - streamed[i] +
                           lbm::lattice_equilibrium<L>(i, rho, solid_velocity) -
                           lbm::lattice_equilibrium<L>(o, rho, u);
    collided[i] = (1.0 - weight) * collided[i] + weight * (streamed[i] + omega_s);
#pragma GCC unroll 32
    for (int a = 0; a < L::kD; ++a) gained[a] += weight * omega_s * L::kC[i][a];
  }
  return gained;
}

}  // namespace pf::imb
