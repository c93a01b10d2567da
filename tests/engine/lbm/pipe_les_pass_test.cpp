// The 3D kernel's SIMD collision with the LES (pipe_fluid_solver.cpp): eight
// cells per vector, a row's last block of eight shifted back over columns
// already collided (nx = 9 here: one whole block and one shifted one). Each
// lane's arithmetic is that of the scalar fused operator
// lattice_collide<L, kOp, true, kForce> (lattice_collision.hpp), so
// these tests hold the kernel to it bit for bit, as
// Smagorinsky.ZeroConstantIs*BitForBit and CollisionForm.Kernel* hold the 2D pass:
// - every fluid cell's post-collision populations after one step() equal the
//   fused operator applied to that cell's streamed populations
//   (streamed_populations(): the pull with the Bouzidi weights and the mass
//   correction), in a round pipe with wall links on every layer, with and
//   without a body force, on rows long enough for several seam and interior cells;
// - with C_s so small that 18 C_s^2 underflows to 0 the LES path gives the plain
//   operator's populations bit for bit over 100 steps (tau* = tau0 exactly).
// This file is compiled without floating-point contraction, as the kernel is
// (engine/CMakeLists.txt): a fused multiply-add in the reference would round
// differently.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <vector>

#include "engine/lbm/lattice_collision.hpp"
#include "engine/lbm/pipe_fluid_solver.hpp"
#include "tests/engine/lbm/pipe_test_flows.hpp"

namespace pf::lbm {
namespace {

using L = D3Q19;

PipeLatticeParameters small_pipe() {
  PipeLatticeParameters lattice;
  lattice.nx = 9;
  lattice.diameter = 9.6;
  return lattice;
}

template <CollisionOperator kOp, bool kForce>
void expect_kernel_is_the_fused_operator() {
  CollisionParameters collision;
  collision.op = kOp;
  collision.tau0 = 0.51;
  collision.smagorinsky_constant = 0.2;
  PipeFluidSolver solver(small_pipe(), collision);
  // A strongly perturbed flow, so that tau* differs from tau0 by up to tens of per cent.
  testing::initialize_perturbed_flow(solver, 11, 0.05, 0.03);
  const std::array<double, 3> accel = kForce ? std::array<double, 3>{2e-5, -1e-6, 3e-6}
                                             : std::array<double, 3>{0, 0, 0};
  solver.set_body_acceleration(accel);
  solver.step();  // a state that is not an equilibrium
  const int n = solver.n(), nx = solver.nx();
  std::vector<std::array<double, L::kQ>> expected;
  std::vector<std::size_t> cells;
  double largest_tau_change = 0;
  for (int k = 0; k < n; ++k) {
    for (int j = 0; j < n; ++j) {
      if (!solver.is_fluid(j, k)) continue;
      for (int x = 0; x < nx; ++x) {
        const std::size_t c = solver.current().index(x, j, k);
        double f[L::kQ];
        solver.streamed_populations(c, f);
        const LatticeCollided<L> out = lattice_collide<L, kOp, true, kForce>(
            f, {collision.tau0, 1.0 / collision.tau0}, 18.0 * 0.2 * 0.2,
            {accel[0], accel[1], accel[2]});
        largest_tau_change = std::max(largest_tau_change, out.tau / collision.tau0 - 1.0);
        std::array<double, L::kQ> e;
        std::copy(f, f + L::kQ, e.begin());
        expected.push_back(e);
        cells.push_back(c);
      }
    }
  }
  solver.step();
  ASSERT_GT(largest_tau_change, 0.02);  // the LES acts on these cells (4% here)
  std::size_t differing = 0;
  for (std::size_t m = 0; m < cells.size(); ++m)
    for (int i = 0; i < L::kQ; ++i) differing += solver.current().direction(i)[cells[m]] != expected[m][i];
  EXPECT_EQ(differing, 0u) << "of " << cells.size() * L::kQ << " populations";
}

TEST(PipeLesPass, RegularizedKernelIsTheFusedOperatorBitForBit) {
  expect_kernel_is_the_fused_operator<CollisionOperator::kRegularized, false>();
}
TEST(PipeLesPass, RegularizedForcedKernelIsTheFusedOperatorBitForBit) {
  expect_kernel_is_the_fused_operator<CollisionOperator::kRegularized, true>();
}
TEST(PipeLesPass, BgkKernelIsTheFusedOperatorBitForBit) {
  expect_kernel_is_the_fused_operator<CollisionOperator::kBgk, false>();
}
TEST(PipeLesPass, BgkForcedKernelIsTheFusedOperatorBitForBit) {
  expect_kernel_is_the_fused_operator<CollisionOperator::kBgk, true>();
}

void expect_les_off_is_the_plain_operator(CollisionOperator op) {
  CollisionParameters plain;
  plain.op = op;
  plain.tau0 = 0.51;
  CollisionParameters les = plain;
  les.smagorinsky_constant = 1e-300;  // selects the LES kernel; 18 C_s^2 underflows to 0
  PipeFluidSolver a(small_pipe(), plain), b(small_pipe(), les);
  for (PipeFluidSolver* s : {&a, &b}) {
    testing::initialize_perturbed_flow(*s, 5, 0.04, 0.01);
    s->set_body_acceleration({1e-5, 0, 0});
  }
  for (int step = 0; step < 100; ++step) {
    a.step();
    b.step();
  }
  EXPECT_EQ(a.current().raw(), b.current().raw());
}

TEST(PipeLesPass, ZeroConstantIsBgkBitForBit) { expect_les_off_is_the_plain_operator(CollisionOperator::kBgk); }
TEST(PipeLesPass, ZeroConstantIsRegularizedBitForBit) {
  expect_les_off_is_the_plain_operator(CollisionOperator::kRegularized);
}

}  // namespace
}  // namespace pf::lbm
