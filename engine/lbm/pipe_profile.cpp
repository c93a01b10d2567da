// Power-law profile in the round pipe (see pipe_profile.hpp).
#include "engine/lbm/pipe_profile.hpp"

#include <cmath>
#include <random>

namespace pf::lbm {

double pipe_power_law_bulk_ratio(double exponent) {
  return 2.0 * exponent * exponent / ((exponent + 1.0) * (2.0 * exponent + 1.0));
}

double pipe_power_law_velocity(const PowerLawProfile& profile, double radius, double r) {
  if (r >= radius) return 0.0;
  return profile.centreline_velocity * std::pow(1.0 - r / radius, 1.0 / profile.exponent);
}

void pipe_power_law_fields(const PowerLawProfile& profile, const PipeFluidSolver& solver,
                           PipeMacroscopic& fields) {
  const std::size_t cells = solver.cells();
  fields.rho.assign(cells, 1.0);
  fields.ux.assign(cells, 0.0);
  fields.uy.assign(cells, 0.0);
  fields.uz.assign(cells, 0.0);
  std::mt19937_64 rng(profile.seed);
  const double amplitude = profile.perturbation * profile.centreline_velocity;
  std::uniform_real_distribution<double> noise(-amplitude, amplitude);
  const PipeCrossSection& section = solver.cross_section();
  for (int k = 0; k < section.n; ++k) {
    for (int j = 0; j < section.n; ++j) {
      if (!solver.is_fluid(j, k)) continue;
      const double u = pipe_power_law_velocity(profile, section.radius, section.radial_distance(j, k));
      // The noise is drawn along the whole axis and kept on this rank's slab:
      // the same field for any number of ranks.
      const AxisSlab& slab = solver.slab();
      for (int global_x = 0; global_x < slab.global_planes; ++global_x) {
        const int x = global_x - slab.first;
        const bool mine = x >= 0 && x < slab.planes;
        const std::size_t c = mine ? solver.index(x, j, k) : 0;
        if (mine) fields.ux[c] = u;
        if (amplitude > 0) {
          const double du = noise(rng), dv = noise(rng), dw = noise(rng);
          if (!mine) continue;
          fields.ux[c] += du;
          fields.uy[c] = dv;
          fields.uz[c] = dw;
        }
      }
    }
  }
}

}  // namespace pf::lbm
