// Initial states for the 3D pipe's tests: a seeded random flow about a mean.
#pragma once

#include <random>
#include <vector>

#include "engine/lbm/pipe_fluid_solver.hpp"

namespace pf::lbm::testing {

// f = f_eq of rho = 1 + noise, u = (mean_ux, 0, 0) + noise, the noise uniform in
// [-amplitude, amplitude], in every cell.
inline void initialize_perturbed_flow(PipeFluidSolver& solver, std::uint64_t seed, double mean_ux,
                                      double amplitude) {
  const std::size_t cells = solver.cells();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> noise(-amplitude, amplitude);
  std::vector<double> rho(cells), ux(cells), uy(cells), uz(cells);
  for (std::size_t c = 0; c < cells; ++c) {
    rho[c] = 1.0 + noise(rng);
    ux[c] = mean_ux + noise(rng);
    uy[c] = noise(rng);
    uz[c] = noise(rng);
  }
  solver.initialize_equilibrium(rho, ux, uy, uz);
}

}  // namespace pf::lbm::testing
