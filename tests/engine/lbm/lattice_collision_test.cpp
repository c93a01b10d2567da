// The lattice-generic collision (engine/lbm/lattice_collision.hpp), instantiated
// for D2Q9, against the 2D kernel's hand-expanded collide_cell (collision.hpp,
// itself checked against method.md's per-direction form in collision_form_test):
// the same operator, so every population must agree to round-off (1e-15 of
// the population scale). And D3Q19's descriptor: weights sum to 1, the second
// moment is c_s^2 I, every direction's opposite is its negative.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "engine/lbm/d3q19.hpp"
#include "engine/lbm/lattice_collision.hpp"

namespace pf::lbm {
namespace {

template <CollisionOperator kOp, bool kLes, bool kForce>
void expect_generic_matches_d2q9_kernel() {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-0.05, 0.05), noise(-2e-3, 2e-3);
  const double tau0 = 0.53, les_coefficient = 18.0 * 0.14 * 0.14;
  const RowRelaxation row{tau0, 1.0 / tau0};
  double worst = 0, worst_tau = 0;
  for (int trial = 0; trial < 500; ++trial) {
    const double ux = u(rng), uy = u(rng), ax = 1e-3 * u(rng), ay = 1e-3 * u(rng);
    double f2[kQ], fg[kQ];
    for (int i = 0; i < kQ; ++i) f2[i] = fg[i] = equilibrium(i, 1.0 + u(rng), ux, uy) + noise(rng) * kWeight[i];
    const CollidedCell a = collide_cell<kOp, kLes, kForce>(f2, row, les_coefficient, ax, ay);
    const LatticeCollided<D2Q9> b =
        lattice_collide<D2Q9, kOp, kLes, kForce>(fg, row, les_coefficient, {ax, ay});
    for (int i = 0; i < kQ; ++i) worst = std::max(worst, std::abs(f2[i] - fg[i]));
    worst_tau = std::max(worst_tau, std::abs(a.tau - b.tau));
    EXPECT_DOUBLE_EQ(a.rho, b.rho);
  }
  EXPECT_LT(worst, 1e-15);
  EXPECT_LT(worst_tau, 1e-14);
}

TEST(LatticeCollision, GenericD2q9MatchesKernelBgk) {
  expect_generic_matches_d2q9_kernel<CollisionOperator::kBgk, false, false>();
  expect_generic_matches_d2q9_kernel<CollisionOperator::kBgk, true, true>();
}

TEST(LatticeCollision, GenericD2q9MatchesKernelRegularized) {
  expect_generic_matches_d2q9_kernel<CollisionOperator::kRegularized, false, true>();
  expect_generic_matches_d2q9_kernel<CollisionOperator::kRegularized, true, false>();
  expect_generic_matches_d2q9_kernel<CollisionOperator::kRegularized, true, true>();
}

TEST(LatticeCollision, D3q19IsASecondOrderIsotropicSet) {
  double weights = 0;
  double second[3][3] = {};
  for (int i = 0; i < D3Q19::kQ; ++i) {
    weights += D3Q19::kWeight[i];
    for (int a = 0; a < 3; ++a) {
      EXPECT_EQ(D3Q19::kC[D3Q19::opposite(i)][a], -D3Q19::kC[i][a]) << i;
      for (int b = 0; b < 3; ++b) second[a][b] += D3Q19::kWeight[i] * D3Q19::kC[i][a] * D3Q19::kC[i][b];
    }
  }
  EXPECT_NEAR(weights, 1.0, 1e-15);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) EXPECT_NEAR(second[a][b], a == b ? 1.0 / 3 : 0.0, 1e-15);
}

TEST(LatticeCollision, D3q19CollisionConservesMassAndMomentum) {
  // Without a force, collision conserves rho and j exactly (to round-off, 1e-15).
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> noise(-1e-3, 1e-3);
  double f[D3Q19::kQ], before_rho = 0, before_j[3] = {};
  for (int i = 0; i < D3Q19::kQ; ++i) {
    f[i] = lattice_equilibrium<D3Q19>(i, 1.01, {0.03, -0.02, 0.01}) + noise(rng) * D3Q19::kWeight[i];
    before_rho += f[i];
    for (int a = 0; a < 3; ++a) before_j[a] += D3Q19::kC[i][a] * f[i];
  }
  lattice_collide<D3Q19, CollisionOperator::kRegularized, true, false>(f, {0.6, 1 / 0.6}, 0.35, {});
  double rho = 0, j[3] = {};
  for (int i = 0; i < D3Q19::kQ; ++i) {
    rho += f[i];
    for (int a = 0; a < 3; ++a) j[a] += D3Q19::kC[i][a] * f[i];
  }
  EXPECT_NEAR(rho, before_rho, 1e-15);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(j[a], before_j[a], 1e-15);
}

}  // namespace
}  // namespace pf::lbm
