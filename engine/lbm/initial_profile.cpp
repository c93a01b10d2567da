// Power-law initial profile (see initial_profile.hpp).
#include "engine/lbm/initial_profile.hpp"

#include <algorithm>
#include <cmath>
#include <random>

namespace pf::lbm {

double power_law_bulk_ratio(double exponent) { return exponent / (exponent + 1.0); }

double power_law_velocity(const PowerLawProfile& profile, int ny, int j) {
  if (j < profile.floor_rows) return 0.0;
  const int rows = ny - profile.floor_rows;
  const double radius = 0.5 * rows;
  const double y = j - profile.floor_rows + 0.5;
  const double wall_distance = std::min(y, rows - y);
  return profile.centreline_velocity * std::pow(wall_distance / radius, 1.0 / profile.exponent);
}

void power_law_fields(const PowerLawProfile& profile, int nx, int ny, MacroscopicFields& fields) {
  const std::size_t n = static_cast<std::size_t>(nx) * ny;
  fields.rho.assign(n, 1.0);
  fields.ux.resize(n);
  fields.uy.assign(n, 0.0);
  std::mt19937_64 rng(profile.seed);
  const double amplitude = profile.perturbation * profile.centreline_velocity;
  std::uniform_real_distribution<double> noise(-amplitude, amplitude);
  for (int j = 0; j < ny; ++j) {
    const double u = power_law_velocity(profile, ny, j);
    for (int i = 0; i < nx; ++i) {
      const std::size_t c = static_cast<std::size_t>(j) * nx + i;
      fields.ux[c] = u;
      if (amplitude > 0 && j >= profile.floor_rows) {
        fields.ux[c] += noise(rng);
        fields.uy[c] = noise(rng);
      }
    }
  }
}

}  // namespace pf::lbm
