// The 3D Taylor-Green vortex u = U sin kx cos ky cos kz, v = -U cos kx sin ky cos kz,
// w = 0 (Taylor & Green 1937) on a periodic D3Q19 box. At U = 1e-3 (Re = U/(nu k)
// about 0.03) the flow is in the Stokes limit, where each velocity component is
// an eigenfunction of the Laplacian with eigenvalue -3k^2: the kinetic energy
// decays as exp(-6 nu k^2 t). The viscosity fitted from the decay must be
// (tau - 1/2)/3 within 1% (issue 13) at 32 cells per wavelength; BGK's error
// grows as (k dx)^2 (1.1% at 24 cells).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "engine/lbm/pipe_fluid_solver.hpp"

namespace pf::lbm {
namespace {

double kinetic_energy(const PipeFluidSolver& solver) {
  PipeMacroscopic m;
  solver.compute_macroscopic(m);
  double e = 0;
  for (std::size_t c = 0; c < m.rho.size(); ++c)
    e += 0.5 * m.rho[c] * (m.ux[c] * m.ux[c] + m.uy[c] * m.uy[c] + m.uz[c] * m.uz[c]);
  return e;
}

double fitted_viscosity(CollisionOperator op, double tau) {
  const int n = 32;
  PipeLatticeParameters lattice;
  lattice.nx = n;
  lattice.boundary = CrossSectionBoundary::kPeriodic;
  lattice.box_cells = n;
  CollisionParameters collision;
  collision.op = op;
  collision.tau0 = tau;
  PipeFluidSolver solver(lattice, collision);
  const double k = 2.0 * std::numbers::pi / n, u0 = 1e-3;
  const std::size_t cells = solver.cells();
  std::vector<double> rho(cells), ux(cells), uy(cells), uz(cells, 0.0);
  for (int kz = 0; kz < n; ++kz) {
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        const double x = i + 0.5, y = j + 0.5, z = kz + 0.5;
        const std::size_t c = solver.current().index(i, j, kz);
        ux[c] = u0 * std::sin(k * x) * std::cos(k * y) * std::cos(k * z);
        uy[c] = -u0 * std::cos(k * x) * std::sin(k * y) * std::cos(k * z);
        // Its pressure p = rho U^2 (cos 2kx + cos 2ky)(cos 2kz + 2) / 16, as density.
        rho[c] = 1.0 + 3.0 * u0 * u0 / 16.0 * (std::cos(2 * k * x) + std::cos(2 * k * y)) *
                           (std::cos(2 * k * z) + 2.0);
      }
    }
  }
  solver.initialize_equilibrium(rho, ux, uy, uz);
  const int t1 = 50, t2 = 350;
  for (int s = 0; s < t1; ++s) solver.step();
  const double e1 = kinetic_energy(solver);
  for (int s = t1; s < t2; ++s) solver.step();
  const double e2 = kinetic_energy(solver);
  return std::log(e1 / e2) / (6.0 * k * k * (t2 - t1));
}

TEST(PipeTaylorGreen3d, DecayGivesViscosity) {
  const double tau = 0.8, expected = (tau - 0.5) / 3.0;
  for (auto op : {CollisionOperator::kBgk, CollisionOperator::kRegularized}) {
    const double nu = fitted_viscosity(op, tau);
    std::printf("D3Q19 %s: fitted nu %.6f, expected %.6f (%.3f%%)\n",
                op == CollisionOperator::kBgk ? "BGK" : "regularized", nu, expected,
                100 * (nu / expected - 1));
    EXPECT_NEAR(nu / expected, 1.0, 0.01);
  }
}

}  // namespace
}  // namespace pf::lbm
