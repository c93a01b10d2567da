// Initial states for the 3D pipe's tests: a seeded random flow about a mean;
// and the count of differing values of a bit-for-bit comparison.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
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

// How many values of a and b differ (and a failure if their sizes do).
inline std::size_t differing(const std::vector<double>& a, const std::vector<double>& b) {
  EXPECT_EQ(a.size(), b.size());
  std::size_t count = 0;
  for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k) count += a[k] != b[k];
  return count;
}

}  // namespace pf::lbm::testing
