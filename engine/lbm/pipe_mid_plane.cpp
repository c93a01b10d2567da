// The axial mid-plane (see pipe_mid_plane.hpp).
#include "engine/lbm/pipe_mid_plane.hpp"

#include <cmath>
#include <vector>

namespace pf::lbm {

void axial_mid_plane(const PipeFluidSolver& solver, const PipeMacroscopic& fields,
                     MacroscopicFields& plane) {
  const int n = solver.n(), rows = n - 2;
  const int nx = static_cast<int>(fields.rho.size() / (std::size_t(n) * n));
  const std::size_t cells = std::size_t(nx) * rows;
  plane.rho.assign(cells, 0.0);
  plane.ux.assign(cells, 0.0);
  plane.uy.assign(cells, 0.0);
  const int k_low = n % 2 == 0 ? n / 2 - 1 : (n - 1) / 2;
  const int k_high = n % 2 == 0 ? n / 2 : k_low;
  for (int r = 0; r < rows; ++r) {
    const int j = r + 1;
    int layers = 0;
    for (int k = k_low; k <= k_high; ++k) layers += solver.is_fluid(j, k) ? 1 : 0;
    if (layers == 0) continue;
    for (int k = k_low; k <= k_high; ++k) {
      if (!solver.is_fluid(j, k)) continue;
      for (int x = 0; x < nx; ++x) {
        const std::size_t c = (std::size_t(k) * n + j) * nx + x, p = std::size_t(r) * nx + x;
        plane.rho[p] += fields.rho[c] / layers;
        plane.ux[p] += fields.ux[c] / layers;
        plane.uy[p] += fields.uy[c] / layers;
      }
    }
  }
}

void pipe_cross_section(const PipeFluidSolver& solver, const PipeMacroscopic& fields, int x,
                        std::vector<double>& speed) {
  const int n = solver.n(), side = n - 2;
  const std::size_t nx = fields.rho.size() / (std::size_t(n) * n);
  speed.assign(std::size_t(side) * side, std::nan(""));
  for (int j = 1; j <= side; ++j) {
    for (int k = 1; k <= side; ++k) {
      if (!solver.is_fluid(j, k)) continue;
      const std::size_t c = (std::size_t(k) * n + j) * nx + std::size_t(x);
      speed[std::size_t(j - 1) * side + (k - 1)] =
          std::sqrt(fields.ux[c] * fields.ux[c] + fields.uy[c] * fields.uy[c] +
                    fields.uz[c] * fields.uz[c]);
    }
  }
}

}  // namespace pf::lbm
