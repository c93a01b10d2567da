// Random near-equilibrium D2Q9 states for kernel comparisons: each cell at
// equilibrium with rho in [0.95, 1.05] and |u_a| <= 0.05, plus a
// non-equilibrium part of up to 2e-3 w_i, so that the stress, the LES and
// the regularization all have something to act on.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "engine/lbm/d2q9.hpp"

namespace pf::lbm {

// Post-collision populations in the LbmField layout (i * cells + y * nx + x).
inline std::vector<double> perturbed_equilibrium_state(int nx, int ny, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-0.05, 0.05), noise(-2e-3, 2e-3);
  const std::size_t cells = static_cast<std::size_t>(nx) * ny;
  std::vector<double> state(kQ * cells);
  for (std::size_t c = 0; c < cells; ++c) {
    const double rho = 1.0 + u(rng), ux = u(rng), uy = u(rng);
    for (int i = 0; i < kQ; ++i) state[i * cells + c] = equilibrium(i, rho, ux, uy) + kWeight[i] * noise(rng);
  }
  return state;
}

}  // namespace pf::lbm
