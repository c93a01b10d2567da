// Drag on a fixed disk in a body-force-driven periodic cell: the square array
// of cylinders in Stokes flow. Reference: Sangani & Acrivos (1982), Int. J.
// Multiphase Flow 8, 193-206, eq. for the square array:
//   F / (mu U) = 4 pi / (-1/2 ln c - 0.738 + c - 0.887 c^2 + 2.038 c^3),
// c the solid area fraction, U the superficial velocity (flux over the cell
// area); their Table 1 gives 24.83 at c = 0.1. A standard check of IMB/PSM
// codes (Strack & Cook 2007; Owen et al. 2011).
//
// Sangani & Acrivos drive the flow with a mean pressure gradient G, so their
// F = G L^2 includes the gradient's push on the cylinder itself (G c L^2). Our
// body force acts on the fluid only, which gives the same flow for G = rho g
// but a fluid force F_ours = rho g (1 - c) L^2 on the cylinder: compare
// F_ours / (1 - c) with their value.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/imb/imb_coupling.hpp"
#include "engine/lbm/fluid_solver.hpp"

namespace pf::imb {
namespace {

double sangani_acrivos_square(double c) {
  return 4.0 * std::numbers::pi / (-0.5 * std::log(c) - 0.738 + c - 0.887 * c * c + 2.038 * c * c * c);
}

struct DragResult {
  double dimensionless_drag;  // F / (mu U)
  double reynolds;
};

DragResult array_drag(int cell, double solid_fraction, Weighting weighting) {
  lbm::CollisionParameters p;
  p.op = lbm::CollisionOperator::kBgk;
  p.tau0 = 0.8;
  const double nu = (p.tau0 - 0.5) / 3.0;
  lbm::FluidSolver fluid(cell, cell, p, lbm::BoundaryY::kPeriodic);
  const std::size_t n = static_cast<std::size_t>(cell) * cell;
  std::vector<double> rho(n, 1.0), zero(n, 0.0);
  fluid.initialize_equilibrium(rho, zero, zero);
  const double g = 1e-6 * 64.0 / (cell * cell);  // keeps Re ~ 1e-2 at every resolution
  fluid.set_body_acceleration(g, 0.0);
  ImbParameters ip;
  ip.weighting = weighting;
  ImbCoupling imb(cell, cell, ip, lbm::BoundaryY::kPeriodic);
  const double radius = cell * std::sqrt(solid_fraction / std::numbers::pi);
  std::vector<SolidBody> body = {{0.5 * cell + 0.25, 0.5 * cell + 0.13, 0, 0, 0, radius}};
  imb.map(body, fluid);
  std::vector<BodyLoad> loads;
  const int steps = static_cast<int>(4.0 * cell * cell / nu);  // slowest mode decays by e^-158
  for (int s = 0; s < steps; ++s) {
    fluid.stream_collide();
    imb.collide(fluid, body, loads);
    fluid.finish_step();
  }
  lbm::MacroscopicFields m;
  fluid.compute_macroscopic(m);
  double flux = 0;
  const auto eps = imb.solid_fraction();
  for (std::size_t c = 0; c < n; ++c) flux += (1.0 - eps[c]) * m.rho[c] * m.ux[c];
  const double u_superficial = flux / static_cast<double>(n);
  const double pressure_gradient_drag = loads[0].fx / (1.0 - solid_fraction);
  return {pressure_gradient_drag / (nu * u_superficial), u_superficial * 2 * radius / nu};
}

TEST(CylinderArrayDrag, ConvergesToSanganiAcrivos) {
  const double c = 0.1;
  const double reference = sangani_acrivos_square(c);
  double previous_error = 1e9;
  for (int cell : {32, 48, 64}) {
    const DragResult r = array_drag(cell, c, Weighting::kNobleTorczynski);
    const double error = r.dimensionless_drag / reference - 1.0;
    std::printf("L = %d cells (a = %.2f): F/(mu U) = %.3f, Sangani-Acrivos %.3f, error %+.2f%% (Re %.1e)\n",
                cell, cell * std::sqrt(c / std::numbers::pi), r.dimensionless_drag, reference,
                100 * error, r.reynolds);
    EXPECT_LT(std::abs(error), std::abs(previous_error)) << "drag must converge under refinement";
    previous_error = error;
  }
  // Measured: -1.4%, -0.3%, +0.05% at a = 5.7, 8.6, 11.4 cells.
  EXPECT_LT(std::abs(previous_error), 0.01);
}

TEST(CylinderArrayDrag, SolidFractionWeightingAlsoConverges) {
  const double c = 0.1;
  const double reference = sangani_acrivos_square(c);
  const DragResult coarse = array_drag(32, c, Weighting::kSolidFraction);
  const DragResult fine = array_drag(64, c, Weighting::kSolidFraction);
  const double coarse_error = coarse.dimensionless_drag / reference - 1;
  const double fine_error = fine.dimensionless_drag / reference - 1;
  std::printf("B = eps: L = 32: %+.2f%%, L = 64: %+.2f%%\n", 100 * coarse_error, 100 * fine_error);
  // B = eps makes partly covered cells act fully: the disk looks larger (drag
  // too high, measured +4.9% and +3.2%), converging more slowly than the
  // study's weighting.
  EXPECT_LT(std::abs(fine_error), std::abs(coarse_error));
  EXPECT_LT(std::abs(fine_error), 0.04);
}

}  // namespace
}  // namespace pf::imb
