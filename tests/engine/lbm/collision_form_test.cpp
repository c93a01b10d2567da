// The kernel's Hermite form of the collision (engine/lbm/collision.hpp)
// against the per-direction form of method.md section 3 (f_eq_i, f_neq_i,
// Guo's S_i one direction at a time), and the kernel's tau* against the
// closed form smagorinsky_tau_inv_rho. Both must agree to round-off. And the
// fluid kernel, whose LES runs as a pass of its own before the collision,
// against the textbook operator cell by cell.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <random>
#include <vector>

#include "engine/lbm/collision.hpp"
#include "engine/lbm/fluid_solver.hpp"
#include "tests/engine/lbm/perturbed_state.hpp"

namespace pf::lbm {
namespace {

// Guo et al. (2002) forcing term for direction i, without the (1 - omega/2) prefactor.
double guo_source(int i, double ux, double uy, double force_x, double force_y) {
  const double cu = kCx[i] * ux + kCy[i] * uy;
  return kWeight[i] * (3.0 * ((kCx[i] - ux) * force_x + (kCy[i] - uy) * force_y) +
                       9.0 * cu * (kCx[i] * force_x + kCy[i] * force_y));
}

// Second-order Hermite projection of the non-equilibrium part (Latt & Chopard 2006).
double regularized_neq(int i, const StressNeq& pi) {
  const double qxx = kCx[i] * kCx[i] - kCs2;
  const double qyy = kCy[i] * kCy[i] - kCs2;
  const double qxy = kCx[i] * kCy[i];
  return kWeight[i] * 4.5 * (qxx * pi.xx + 2.0 * qxy * pi.xy + qyy * pi.yy);
}

// The per-direction operator, as method.md writes it.
double reference_collide(double (&f)[kQ], CollisionOperator op, bool les, double tau0, double cs,
                         double ax, double ay) {
  const CellMoments m = cell_moments(f, ax, ay);
  double feq[kQ], neq[kQ];
  for (int i = 0; i < kQ; ++i) {
    feq[i] = equilibrium(i, m.rho, m.ux, m.uy);
    neq[i] = f[i] - feq[i];
  }
  const double diag = neq[5] + neq[6] + neq[7] + neq[8];
  const StressNeq pi{neq[1] + neq[3] + diag, neq[5] - neq[6] + neq[7] - neq[8],
                     neq[2] + neq[4] + diag};
  const double tau = les ? smagorinsky_tau_inv_rho(tau0, cs, pi, m.inv_rho) : tau0;
  const double omega = 1.0 / tau;
  for (int i = 0; i < kQ; ++i) {
    double part = neq[i];
    if (op == CollisionOperator::kRegularized)
      part = regularized_neq(i, pi) - 1.5 * kWeight[i] * m.rho * (kCx[i] * ax + kCy[i] * ay);
    f[i] = feq[i] + (1.0 - omega) * part +
           (1.0 - 0.5 * omega) * guo_source(i, m.ux, m.uy, m.rho * ax, m.rho * ay);
  }
  return tau;
}

template <CollisionOperator kOp, bool kLes>
void expect_forms_agree() {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-0.05, 0.05), noise(-2e-3, 2e-3);
  const double tau0 = 0.50003, cs = 0.14;
  double worst = 0, worst_tau = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const double rho = 1.0 + u(rng), ux = u(rng), uy = u(rng);
    const double ax = 1e-5 * u(rng), ay = 1e-5 * u(rng);
    double a[kQ], b[kQ];
    for (int i = 0; i < kQ; ++i) a[i] = b[i] = equilibrium(i, rho, ux, uy) + kWeight[i] * noise(rng);
    const double tau_ref = reference_collide(a, kOp, kLes, tau0, cs, ax, ay);
    const CollidedCell c = collide_cell<kOp, kLes, true>(b, {tau0, 1.0 / tau0}, 18.0 * cs * cs, ax, ay);
    for (int i = 0; i < kQ; ++i) worst = std::max(worst, std::abs(a[i] - b[i]) / kWeight[i]);
    worst_tau = std::max(worst_tau, std::abs(c.tau / tau_ref - 1.0));
  }
  EXPECT_LT(worst, 1e-14) << "largest |f_i - f_i,ref| / w_i";
  EXPECT_LT(worst_tau, 1e-15) << "largest relative difference of tau*";
}

TEST(CollisionForm, BgkMatchesThePerDirectionForm) { expect_forms_agree<CollisionOperator::kBgk, false>(); }
TEST(CollisionForm, BgkLesMatchesThePerDirectionForm) { expect_forms_agree<CollisionOperator::kBgk, true>(); }
TEST(CollisionForm, RegularizedMatchesThePerDirectionForm) {
  expect_forms_agree<CollisionOperator::kRegularized, false>();
}
TEST(CollisionForm, RegularizedLesMatchesThePerDirectionForm) {
  expect_forms_agree<CollisionOperator::kRegularized, true>();
}

TEST(CollisionForm, KernelTauIsTheClosedFormToRoundOff) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> d(-0.05, 0.05);
  for (int k = 0; k < 100000; ++k) {
    const StressNeq pi{d(rng), d(rng), d(rng)};
    const double tau0 = 0.5 + std::abs(d(rng)) * 1e-2, cs = 0.1 + std::abs(d(rng));
    const double inv_rho = 1.0 / (1.0 + d(rng));
    const LesRelaxation les = smagorinsky_relaxation({tau0, 1.0 / tau0}, 18.0 * cs * cs, pi, inv_rho);
    const double closed = smagorinsky_tau_inv_rho(tau0, cs, pi, inv_rho);
    EXPECT_NEAR(les.tau, closed, 1e-15 * closed);
    EXPECT_NEAR(les.omega, 1.0 / closed, 1e-15 / closed);
  }
}

// The Smagorinsky relaxation time as Hou et al. (1996) and Malaspinas & Sagaut
// (2012) write it, with nothing folded: nu_t = (C_s Delta)^2 |S| with
// |S| = 3 sqrt(2) |Pi| / (2 rho tau*) and |Pi| = sqrt(Pi:Pi), so that
// tau* = (tau0 + sqrt(tau0^2 + 18 sqrt(2) C_s^2 |Pi| / rho)) / 2 (Delta = 1).
double textbook_smagorinsky_tau(double tau0, double cs, const double (&neq)[kQ], double rho) {
  double pi[2][2] = {{0, 0}, {0, 0}};
  for (int i = 0; i < kQ; ++i) {
    const int c[2] = {kCx[i], kCy[i]};
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b) pi[a][b] += c[a] * c[b] * neq[i];
  }
  double pi_pi = 0;
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b) pi_pi += pi[a][b] * pi[a][b];
  return 0.5 * (tau0 + std::sqrt(tau0 * tau0 + 18.0 * std::sqrt(2.0) * cs * cs * std::sqrt(pi_pi) / rho));
}

// One step of the fluid kernel from random near-equilibrium states against the
// per-direction operator with the textbook tau*, cell by cell: the kernel's
// SIMD collision with the LES fused must give the same populations to round-off
// (1e-14 for |f_i - f_i,ref| / w_i, as above), and the relaxation it computes
// them with (cell_relaxation) the textbook tau* to 1e-15 relative.
void expect_kernel_matches_textbook(CollisionOperator op, StreamingScheme streaming) {
  const int nx = 300, ny = 12;  // 298-cell interior rows: whole SIMD blocks and a remainder
  const double tau0 = 0.50003, cs = 0.14, ax = 3e-6, ay = -1e-6;
  CollisionParameters p;
  p.op = op;
  p.tau0 = tau0;
  p.smagorinsky_constant = cs;
  FluidSolver solver(nx, ny, p, BoundaryY::kPeriodic, streaming);
  FluidSolver covering(nx, ny, p, BoundaryY::kPeriodic, streaming);
  solver.set_body_acceleration(ax, ay);
  covering.set_body_acceleration(ax, ay);
  const std::size_t cells = static_cast<std::size_t>(nx) * ny;
  const std::vector<double> state = perturbed_equilibrium_state(nx, ny, 23);
  solver.restore_post_collision_populations(state);
  covering.restore_post_collision_populations(state);
  // Every cell covered, with solid fraction 0: the covered spans' code path.
  std::vector<std::uint32_t> all(cells);
  std::iota(all.begin(), all.end(), 0u);
  covering.set_covered_cells(all);
  // The populations each cell collides, before the step moves them.
  std::vector<double> expected(kQ * cells), expected_tau(cells), tau(cells);
  for (int y = 0; y < ny; ++y) {
    for (int x = 0; x < nx; ++x) {
      const std::size_t c = static_cast<std::size_t>(y) * nx + x;
      double f[kQ];
      solver.streamed_populations(x, y, f);
      const CellMoments m = cell_moments(f, ax, ay);
      double neq[kQ];
      for (int i = 0; i < kQ; ++i) neq[i] = f[i] - equilibrium(i, m.rho, m.ux, m.uy);
      expected_tau[c] = textbook_smagorinsky_tau(tau0, cs, neq, m.rho);
      const RowRelaxation row{tau0, 1.0 / tau0};
      const double les_coefficient = 18.0 * cs * cs;
      tau[c] = op == CollisionOperator::kRegularized
                   ? cell_relaxation<CollisionOperator::kRegularized, true, true>(f, row, les_coefficient, ax, ay).tau
                   : cell_relaxation<CollisionOperator::kBgk, true, true>(f, row, les_coefficient, ax, ay).tau;
      reference_collide(f, op, true, tau0, cs, ax, ay);
      for (int i = 0; i < kQ; ++i) expected[i * cells + c] = f[i];
    }
  }
  solver.step();
  covering.step();
  double worst_tau = 0;
  for (std::size_t c = 0; c < cells; ++c) worst_tau = std::max(worst_tau, std::abs(tau[c] / expected_tau[c] - 1.0));
  const std::vector<double> result = solver.post_collision_populations();
  double worst = 0;
  for (int i = 0; i < kQ; ++i)
    for (std::size_t c = 0; c < cells; ++c)
      worst = std::max(worst, std::abs(result[i * cells + c] - expected[i * cells + c]) / kWeight[i]);
  EXPECT_LT(worst_tau, 1e-15) << "largest relative difference of tau* from the textbook form";
  EXPECT_LT(worst, 1e-14) << "largest |f_i - f_i,ref| / w_i";
  // Covering a cell with solid fraction 0 changes nothing in its arithmetic.
  EXPECT_EQ(result, covering.post_collision_populations());
}

TEST(CollisionForm, KernelRegularizedLesIsTheTextbookOperatorAa) {
  expect_kernel_matches_textbook(CollisionOperator::kRegularized, StreamingScheme::kAa);
}
TEST(CollisionForm, KernelRegularizedLesIsTheTextbookOperatorPull) {
  expect_kernel_matches_textbook(CollisionOperator::kRegularized, StreamingScheme::kPull);
}
TEST(CollisionForm, KernelBgkLesIsTheTextbookOperator) {
  expect_kernel_matches_textbook(CollisionOperator::kBgk, StreamingScheme::kAa);
}

}  // namespace
}  // namespace pf::lbm
