// Float32 population storage (docs/method.md section 3, "Storage precision"):
// the lattice stores f_i - w_i in float32 (the shift FluidX3D uses, Lehmann
// et al. 2022) and the kernel computes in float64. The stored deviation from
// rest is rounded to 2^-24 of itself, not f_i to 2^-24 of f_i.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "engine/lbm/fluid_solver.hpp"
#include "engine/lbm/initial_profile.hpp"

namespace pf::lbm {
namespace {

constexpr double kFloat32Epsilon = 0x1p-24;  // unit round-off of float32

std::vector<double> random_state(int nx, int ny, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-0.05, 0.05), noise(-2e-3, 2e-3);
  const std::size_t cells = static_cast<std::size_t>(nx) * ny;
  std::vector<double> f(kQ * cells);
  for (std::size_t c = 0; c < cells; ++c) {
    const double rho = 1.0 + 0.1 * u(rng), ux = u(rng), uy = u(rng);
    for (int i = 0; i < kQ; ++i) f[i * cells + c] = equilibrium(i, rho, ux, uy) + kWeight[i] * noise(rng);
  }
  return f;
}

CollisionParameters les_parameters() {
  CollisionParameters p;
  p.tau0 = 0.50003;
  p.smagorinsky_constant = 0.14;
  return p;
}

TEST(Float32Storage, RoundTripKeepsTheDeviationFromRestTo2ToTheMinus24) {
  const int nx = 40, ny = 10;
  FluidSolver solver(nx, ny, les_parameters(), BoundaryY::kWalls, StreamingScheme::kAa,
                     PopulationPrecision::kFloat32);
  const std::vector<double> f = random_state(nx, ny, 3);
  solver.restore_post_collision_populations(f);
  const std::vector<double> back = solver.post_collision_populations();
  const std::size_t cells = static_cast<std::size_t>(nx) * ny;
  double worst = 0, worst_unshifted = 0;
  for (std::size_t k = 0; k < f.size(); ++k) {
    const double deviation = f[k] - kWeight[k / cells];
    // Half a float32 ulp of the deviation, plus the double rounding of adding w_i back.
    const double bound = kFloat32Epsilon * std::abs(deviation) + 0x1p-53;
    worst = std::max(worst, std::abs(back[k] - f[k]) / bound);
    worst_unshifted = std::max(worst_unshifted, std::abs(static_cast<float>(f[k]) - f[k]) /
                                                    (kFloat32Epsilon * std::abs(deviation)));
  }
  EXPECT_LE(worst, 1.0) << "largest round-trip error in units of its bound";
  // Without the shift float32 would lose 1-2 orders of magnitude more of the deviation.
  EXPECT_GT(worst_unshifted, 10.0);
}

TEST(Float32Storage, StoredStateRoundTripsBitForBitAfterAnOddAaStep) {
  const int nx = 30, ny = 12;
  FluidSolver a(nx, ny, les_parameters(), BoundaryY::kWalls, StreamingScheme::kAa,
                PopulationPrecision::kFloat32);
  a.restore_post_collision_populations(random_state(nx, ny, 5));
  a.set_body_acceleration(1e-6, 0.0);
  a.step();  // the AA lattice now holds streamed populations
  std::vector<double> scratch;
  const std::span<const double> stored = a.stored_populations(scratch);
  const std::vector<double> saved(stored.begin(), stored.end());
  for (double v : saved) ASSERT_EQ(static_cast<double>(static_cast<float>(v)), v) << "not a float32";
  FluidSolver b(nx, ny, les_parameters(), BoundaryY::kWalls, StreamingScheme::kAa,
                PopulationPrecision::kFloat32);
  b.restore_stored_populations(saved);
  b.set_body_acceleration(1e-6, 0.0);
  std::vector<double> scratch_b;
  const std::span<const double> restored = b.stored_populations(scratch_b);
  EXPECT_EQ(saved, std::vector<double>(restored.begin(), restored.end()));
  a.step();
  b.step();
  EXPECT_EQ(a.post_collision_populations(), b.post_collision_populations());
}

TEST(Float32Storage, ArithmeticIsFloat64OnlyTheStoreRounds) {
  // From a state both precisions hold alike, one step of each differs only by
  // the final rounding of the stored f_i - w_i: a float32 arithmetic would
  // differ by ~2^-24 of f_i itself, ~100 times more.
  const int nx = 40, ny = 10;
  for (auto op : {CollisionOperator::kBgk, CollisionOperator::kRegularized}) {
    CollisionParameters p = les_parameters();
    p.op = op;
    FluidSolver single(nx, ny, p, BoundaryY::kWalls, StreamingScheme::kPull,
                       PopulationPrecision::kFloat32);
    FluidSolver dual(nx, ny, p, BoundaryY::kWalls, StreamingScheme::kPull);
    single.restore_post_collision_populations(random_state(nx, ny, 9));
    dual.restore_post_collision_populations(single.post_collision_populations());
    single.set_body_acceleration(2e-6, 0.0);
    dual.set_body_acceleration(2e-6, 0.0);
    single.step();
    dual.step();
    const std::vector<double> a = single.post_collision_populations();
    const std::vector<double> b = dual.post_collision_populations();
    const std::size_t cells = static_cast<std::size_t>(nx) * ny;
    double worst = 0;
    for (std::size_t k = 0; k < a.size(); ++k) {
      const double bound = kFloat32Epsilon * std::abs(b[k] - kWeight[k / cells]) + 0x1p-52;
      worst = std::max(worst, std::abs(a[k] - b[k]) / bound);
    }
    EXPECT_LE(worst, 1.0) << "largest difference in units of one float32 rounding of f_i - w_i";
  }
}

}  // namespace
}  // namespace pf::lbm
