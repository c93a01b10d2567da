// The closed box of the 3D lattice (the ten Cate settling box): the square
// duct's flat cross-section walls and the end walls at x = 0 and x = nx, both
// half-way bounce-back with the wall midway between nodes.
//
// References and tolerances:
// - Square-duct Poiseuille flow under a body force g along the axis: the
//   series solution u(y, z) = 4 g a^2 / (nu pi^3) sum_{i odd} (-1)^((i-1)/2) / i^3
//   [1 - cosh(i pi z / a) / cosh(i pi / 2)] cos(i pi y / a), y and z from the
//   duct's centre, a its side (White, Viscous Fluid Flow, 3rd ed., eq. 3-48
//   with b = c = a/2). Half-way bounce-back is second order: the error must
//   fall at least 3.5 times from a = 8 to a = 16 cells and stay below the
//   bounds measured (below).
// - Plane Poiseuille flow between the end walls (a periodic cross-section,
//   the force across the axis): u(x) = g x (H - x) / (2 nu), x from the bottom
//   wall. For BGK with half-way bounce-back the profile is the parabola
//   plus a uniform slip that vanishes at tau = 1/2 + sqrt(3/16) (He, Zou, Luo
//   & Dembo 1997, J. Stat. Phys. 87, 115): there the error must be round-off,
//   at tau = 0.8 second order.
// - Mass in the closed box (all six faces half-way bounce-back): every
//   outgoing population returns, so only round-off changes the total; the
//   same for the regularized operator and with the IMB's solid term, which
//   conserves each cell's mass: relative drift below 1e-12 over the run.
// - The box over 2 and 3 ranks (threads, thread_ring_communicator.hpp) gives
//   the same bits as one rank: the end walls live on the first and last rank.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "engine/lbm/pipe_fluid_solver.hpp"
#include "tests/engine/lbm/pipe_test_flows.hpp"
#include "tests/engine/lbm/thread_ring_communicator.hpp"

namespace pf::lbm {
namespace {

PipeFluidSolver at_rest(const PipeLatticeParameters& lattice, CollisionOperator op, double tau,
                        SlabCommunicator& comm = single_rank()) {
  CollisionParameters collision;
  collision.op = op;
  collision.tau0 = tau;
  PipeFluidSolver solver(lattice, collision, comm);
  const std::size_t cells = solver.cells();
  std::vector<double> rho(cells, 1.0), zero(cells, 0.0);
  solver.initialize_equilibrium(rho, zero, zero, zero);
  return solver;
}

double square_duct_exact(double y, double z, double a, double g, double nu) {
  double sum = 0;
  for (int i = 1; i < 80; i += 2) {
    const double sign = ((i - 1) / 2) % 2 == 0 ? 1.0 : -1.0;
    const double k = i * std::numbers::pi / a;
    sum += sign / (double(i) * i * i) * (1.0 - std::cosh(k * z) / std::cosh(0.5 * i * std::numbers::pi)) *
           std::cos(k * y);
  }
  return 4.0 * g * a * a / (nu * std::pow(std::numbers::pi, 3)) * sum;
}

double square_duct_error(int side, CollisionOperator op, double tau) {
  PipeLatticeParameters lattice;
  lattice.nx = 1;
  lattice.boundary = CrossSectionBoundary::kSquareDuct;
  lattice.box_cells = side;
  PipeFluidSolver solver = at_rest(lattice, op, tau);
  const double nu = (tau - 0.5) / 3.0, g = 1e-6 * 256.0 / (side * side);
  solver.set_body_acceleration({g, 0, 0});
  // The slowest mode decays as exp(-2 pi^2 nu t / a^2): a^2 / nu steps leave e^-20.
  const int steps = static_cast<int>(side * side / nu);
  for (int s = 0; s < steps; ++s) solver.step();
  PipeMacroscopic m;
  solver.compute_macroscopic(m);
  const PipeCrossSection& section = solver.cross_section();
  double err2 = 0, ref2 = 0;
  for (int k = 0; k < section.n; ++k)
    for (int j = 0; j < section.n; ++j) {
      if (!solver.is_fluid(j, k)) continue;
      const double exact =
          square_duct_exact(j + 0.5 - section.centre, k + 0.5 - section.centre, side, g, nu);
      const double u = m.ux[solver.current().index(0, j, k)];
      err2 += (u - exact) * (u - exact);
      ref2 += exact * exact;
    }
  return std::sqrt(err2 / ref2);
}

double end_wall_error(int height, double tau) {
  PipeLatticeParameters lattice;
  lattice.nx = height;
  lattice.boundary = CrossSectionBoundary::kPeriodic;
  lattice.box_cells = 1;
  lattice.closed_ends = true;
  PipeFluidSolver solver = at_rest(lattice, CollisionOperator::kBgk, tau);
  const double nu = (tau - 0.5) / 3.0, g = 1e-6 * 256.0 / (height * height);
  solver.set_body_acceleration({0, g, 0});
  const int steps = static_cast<int>(3.0 * height * height / nu);  // e^-30 of the slowest mode
  for (int s = 0; s < steps; ++s) solver.step();
  PipeMacroscopic m;
  solver.compute_macroscopic(m);
  double err2 = 0, ref2 = 0;
  for (int x = 0; x < height; ++x) {
    const double exact = g * (x + 0.5) * (height - x - 0.5) / (2.0 * nu);
    const double u = m.uy[solver.current().index(x, 0, 0)];
    err2 += (u - exact) * (u - exact);
    ref2 += exact * exact;
  }
  return std::sqrt(err2 / ref2);
}

TEST(ClosedBoxWalls, SquareDuctLinksAreHalfWay) {
  const PipeCrossSection section = square_duct_cross_section(6);
  int fluid = 0;
  for (int k = 0; k < section.n; ++k)
    for (int j = 0; j < section.n; ++j) fluid += section.is_fluid(j, k);
  EXPECT_EQ(fluid, 36);
  const std::vector<WallLink> links = wall_links(section);
  // Per side 6 cells with one axis link and two diagonals in the plane (y, z)
  // and four diagonals with x, less the two corner diagonals counted twice:
  // 4 sides x 6 x 5 - 4 corners x 1 = 116.
  EXPECT_EQ(links.size(), 116u);
  for (const WallLink& link : links) EXPECT_DOUBLE_EQ(link.q, 0.5);
}

TEST(ClosedBoxWalls, SquareDuctPoiseuilleConvergesAtSecondOrder) {
  for (CollisionOperator op : {CollisionOperator::kBgk, CollisionOperator::kRegularized}) {
    const double coarse = square_duct_error(8, op, 0.8), fine = square_duct_error(16, op, 0.8);
    std::printf("square duct (%s, tau 0.8): L2 error %.3e at a = 8, %.3e at a = 16 (ratio %.2f)\n",
                op == CollisionOperator::kBgk ? "BGK" : "regularized", coarse, fine, coarse / fine);
    EXPECT_GT(coarse / fine, 3.5);
    EXPECT_LT(fine, 0.01);
  }
}

TEST(ClosedBoxWalls, EndWallsHoldPlanePoiseuille) {
  const double magic = end_wall_error(8, 0.5 + std::sqrt(3.0 / 16.0));
  const double coarse = end_wall_error(8, 0.8), fine = end_wall_error(16, 0.8);
  std::printf("between the end walls (BGK): L2 error %.3e at the exact tau; at tau 0.8 %.3e (H = 8), "
              "%.3e (H = 16)\n",
              magic, coarse, fine);
  EXPECT_LT(magic, 1e-9);
  EXPECT_GT(coarse / fine, 3.5);
  EXPECT_LT(fine, 0.01);
}

double mass_drift(CollisionOperator op) {
  PipeLatticeParameters lattice;
  lattice.nx = 14;
  lattice.boundary = CrossSectionBoundary::kSquareDuct;
  lattice.box_cells = 10;
  lattice.closed_ends = true;
  CollisionParameters collision;
  collision.op = op;
  collision.tau0 = 0.56;
  PipeFluidSolver solver(lattice, collision);
  testing::initialize_perturbed_flow(solver, 5, 0.02, 0.01);
  solver.set_body_acceleration({-3e-5, 1e-5, 0});
  double mass0 = 0, mass = 0;
  for (int s = 0; s < 800; ++s) {
    const PipeStepTotals t = solver.step();
    if (s == 0) mass0 = t.mass;
    mass = t.mass;
  }
  return std::abs(mass / mass0 - 1.0);
}

TEST(ClosedBoxWalls, MassIsConservedToRoundOff) {
  for (CollisionOperator op : {CollisionOperator::kBgk, CollisionOperator::kRegularized}) {
    const double drift = mass_drift(op);
    std::printf("closed box mass drift over 800 steps: %.2e\n", drift);
    EXPECT_LT(drift, 1e-12);
  }
}

std::vector<double> closed_box_on(int ranks) {
  std::vector<double> whole;
  pf::testing::run_on_thread_ring(ranks, [&whole](SlabCommunicator& comm) {
    omp_set_num_threads(1);
    PipeLatticeParameters lattice;
    lattice.nx = 9;
    lattice.boundary = CrossSectionBoundary::kSquareDuct;
    lattice.box_cells = 5;
    lattice.closed_ends = true;
    CollisionParameters collision;
    collision.tau0 = 0.7;
    PipeFluidSolver solver(lattice, collision, comm);
    // The same field on every rank count: each rank takes its planes of one seeded global field.
    const AxisSlab& slab = solver.slab();
    PipeFluidSolver whole_box(lattice, collision);
    testing::initialize_perturbed_flow(whole_box, 9, 0.01, 0.01);
    for (int i = 0; i < D3Q19::kQ; ++i)
      for (std::size_t row = 0; row < std::size_t(solver.n()) * solver.n(); ++row)
        for (int x = 0; x < slab.planes; ++x)
          solver.current().direction(i)[row * slab.planes + x] =
              whole_box.current().direction(i)[row * lattice.nx + slab.first + x];
    solver.exchange_halo();
    solver.set_body_acceleration({-2e-5, 0, 0});
    for (int s = 0; s < 40; ++s) solver.step();
    std::vector<double> direction, all;
    for (int i = 0; i < D3Q19::kQ; ++i) {
      gather_rows_to_first(comm, slab, std::size_t(solver.n()) * solver.n(),
                           {solver.current().direction(i), solver.cells()}, direction);
      all.insert(all.end(), direction.begin(), direction.end());
    }
    if (comm.is_first()) whole = all;
  });
  return whole;
}

TEST(ClosedBoxWalls, TwoAndThreeRanksAreBitIdenticalToOne) {
  const std::vector<double> one = closed_box_on(1);
  for (int ranks : {2, 3}) {
    const std::vector<double> many = closed_box_on(ranks);
    ASSERT_EQ(one.size(), many.size());
    std::size_t differing = 0;
    for (std::size_t i = 0; i < one.size(); ++i) differing += one[i] != many[i];
    EXPECT_EQ(differing, 0u) << ranks << " ranks";
  }
}

}  // namespace
}  // namespace pf::lbm
