// Solid fraction through ImbCoupling::map (docs/method.md section 5): summed over
// the lattice it must give the disk's area. Reference: the exact area pi r^2,
// or, for a disk cut by the bottom wall at y = 0, pi r^2 minus the circular
// segment below the wall, r^2 acos(d/r) - d sqrt(r^2 - d^2) with d the
// centre's height (elementary geometry). Tolerance 0.5% (issue 4); the exact
// circle-square areas make the measured error round-off (~1e-13).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <vector>

#include "engine/imb/circle_cell_area.hpp"
#include "engine/imb/imb_coupling.hpp"
#include "engine/lbm/fluid_solver.hpp"

namespace pf::imb {
namespace {

constexpr double kTolerance = 0.005;

double mapped_area(int nx, int ny, lbm::BoundaryY boundary, const std::vector<SolidBody>& bodies) {
  ImbCoupling imb(nx, ny, ImbParameters{}, boundary);
  imb.map(bodies);
  double sum = 0;
  for (double eps : imb.solid_fraction()) {
    EXPECT_GE(eps, 0.0);
    EXPECT_LE(eps, 1.0);
    sum += eps;
  }
  return sum;
}

// Area of the disk of radius r centred at height d above the wall that lies above it.
double area_above_wall(double r, double d) {
  const double full = std::numbers::pi * r * r;
  if (d >= r) return full;
  const double segment = r * r * std::acos(d / r) - d * std::sqrt(r * r - d * d);
  return full - segment;
}

void expect_area(const char* name, double measured, double reference) {
  const double error = measured / reference - 1.0;
  std::printf("%-34s mapped %.9f cells^2, exact %.9f, error %+.2e\n", name, measured, reference, error);
  EXPECT_LT(std::abs(error), kTolerance) << name;
}

TEST(ImbSolidFraction, InteriorDiskSumsToItsArea) {
  for (double r : {3.3, 6.0, 10.0, 17.25}) {
    const std::vector<SolidBody> body = {{40.37, 31.81, 0, 0, 0, r}};
    expect_area("interior disk", mapped_area(96, 64, lbm::BoundaryY::kWalls, body),
                std::numbers::pi * r * r);
  }
}

TEST(ImbSolidFraction, DiskStraddlingThePeriodicSeam) {
  // Centres on either side of x = 0 (and exactly on it): the cells past the
  // seam wrap to the other end of the lattice.
  const double r = 7.4;
  for (double x : {0.0, 2.6, 59.1, -1.3}) {
    const std::vector<SolidBody> body = {{x, 20.45, 0, 0, 0, r}};
    expect_area("disk across the seam", mapped_area(60, 40, lbm::BoundaryY::kWalls, body),
                std::numbers::pi * r * r);
  }
}

TEST(ImbSolidFraction, DiskStraddlingTheSeamOfALatticePeriodicInY) {
  // A lattice periodic in y (the tests' quiescent boxes) wraps a body across its bottom and top
  // rows as it does across x = 0: the whole area is mapped, none of it clipped as by a wall.
  const double r = 6.3;
  for (double y : {0.0, 1.7, 39.2, 20.5}) {
    const std::vector<SolidBody> body = {{30.4, y, 0, 0, 0, r}};
    expect_area("disk across the y seam", mapped_area(60, 40, lbm::BoundaryY::kPeriodic, body),
                std::numbers::pi * r * r);
  }
  // And across both seams at once.
  const std::vector<SolidBody> corner = {{59.5, 0.3, 0, 0, 0, r}};
  expect_area("disk across both seams", mapped_area(60, 40, lbm::BoundaryY::kPeriodic, corner),
              std::numbers::pi * r * r);
}

TEST(ImbSolidFraction, DiskTouchingOrCutByTheBottomWall) {
  const double r = 10.0;
  // d = r: resting on the wall (the study's initial bed); d < r: overlapping
  // it (a contact), only the part inside the pipe counts.
  for (double d : {r, 0.9 * r, 0.5 * r}) {
    const std::vector<SolidBody> body = {{30.2, d, 0, 0, 0, r}};
    expect_area("disk on / into the bottom wall", mapped_area(80, 50, lbm::BoundaryY::kWalls, body),
                area_above_wall(r, d));
  }
}

TEST(ImbSolidFraction, OverlappingDisksAreClippedAtOne) {
  // Two coincident disks: each cell holds min(1, 2 a_cell), a_cell the exact
  // circle-square area, not 2 a_cell (docs/method.md section 5: sum, clip at 1).
  const double r = 8.0, x = 30.3, y = 25.6;
  const int nx = 64, ny = 50;
  const std::vector<SolidBody> bodies = {{x, y, 0, 0, 0, r}, {x, y, 0, 0, 0, r}};
  ImbCoupling imb(nx, ny, ImbParameters{}, lbm::BoundaryY::kWalls);
  imb.map(bodies);
  double worst = 0;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double expected = std::min(1.0, 2.0 * circle_rectangle_area(x, y, r, i, j, i + 1, j + 1));
      worst = std::max(worst, std::abs(imb.solid_fraction()[j * nx + i] - expected));
    }
  std::printf("two coincident disks: worst cell error against min(1, 2 a) %.1e\n", worst);
  EXPECT_LT(worst, 1e-12);
}

TEST(ImbSolidFraction, IncrementalMappingEqualsAFreshMap) {
  // One coupling maps a sequence of moves (within the same cells, across
  // cell boundaries, across the seam, into contact with another body, at
  // rest); a fresh coupling maps each configuration from scratch. The solid
  // fractions must agree bit for bit, and the cut cells' areas must be the
  // exact circle_rectangle_area ones.
  const int nx = 60, ny = 40;
  ImbCoupling incremental(nx, ny, ImbParameters{}, lbm::BoundaryY::kWalls);
  std::vector<SolidBody> bodies = {{20.3, 15.2, 0, 0, 0, 6.5}, {45.1, 22.7, 0, 0, 0, 5.0}};
  for (int move = 0; move < 40; ++move) {
    bodies[0].x += 0.013 * move;
    bodies[0].y += (move % 7 == 0) ? 0.0 : 0.0021;
    if (move % 3 != 0) bodies[1].x += 0.9;  // reaches the seam and wraps
    if (bodies[1].x >= nx) bodies[1].x -= nx;
    incremental.map(bodies);
    ImbCoupling fresh(nx, ny, ImbParameters{}, lbm::BoundaryY::kWalls);
    fresh.map(bodies);
    ASSERT_EQ(incremental.covered_cells(), fresh.covered_cells()) << "move " << move;
    for (std::size_t c = 0; c < fresh.solid_fraction().size(); ++c)
      ASSERT_EQ(incremental.solid_fraction()[c], fresh.solid_fraction()[c]) << "move " << move;
  }
  const SolidBody& b = bodies[0];
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      // The ring of cut cells (interior cells are 1 exactly, not the closed form's 1 - 1e-16).
      const double eps = incremental.solid_fraction()[j * nx + i];
      if (eps > 0.0 && eps < 1.0 && std::abs(i + 0.5 - b.x) < 10) {
        EXPECT_EQ(eps, circle_rectangle_area(b.x, b.y, b.radius, i, j, i + 1, j + 1));
      }
    }
  }
}

TEST(ImbSolidFraction, EditedBedGivesAFreshMapsLoadsBitForBit) {
  // A bed of touching disks (cells shared by two bodies) beside a static solid: each move
  // takes some bodies across cell boundaries (cells enter and leave the covered list, which is
  // edited in place), moves others within their cells and leaves the rest at rest. The loads
  // and the blended populations must be those of a fresh map bit for bit; so must the covered
  // cells the fluid is handed.
  const int nx = 72, ny = 24;
  lbm::CollisionParameters p;
  p.tau0 = 0.7;
  p.smagorinsky_constant = 0.14;
  lbm::FluidSolver fluid(nx, ny, p, lbm::BoundaryY::kWalls);
  const std::size_t cells = static_cast<std::size_t>(nx) * ny;
  std::vector<double> rho(cells, 1.0), ux(cells), uy(cells);
  for (std::size_t c = 0; c < cells; ++c) {
    ux[c] = 0.02 + 0.001 * std::sin(0.37 * static_cast<double>(c));
    uy[c] = 0.001 * std::cos(0.23 * static_cast<double>(c));
  }
  fluid.initialize_equilibrium(rho, ux, uy);
  std::vector<std::uint32_t> wall;
  for (int y = 0; y < ny; ++y) wall.push_back(static_cast<std::uint32_t>(y * nx + nx - 1));
  std::vector<SolidBody> bodies;
  for (int k = 0; k < 9; ++k)
    bodies.push_back({4.2 + 7.1 * k, 3.6 + (k % 2) * 5.4, 0.01 * k, -0.002 * k, 0.001 * (k - 4), 3.7});
  ImbCoupling incremental(nx, ny, ImbParameters{}, lbm::BoundaryY::kWalls);
  incremental.set_static_solid(wall);
  for (int move = 0; move < 24; ++move) {
    for (std::size_t k = 0; k < bodies.size(); ++k) {
      if ((move + k) % 3 == 0) continue;                    // at rest
      bodies[k].x += (move + k) % 3 == 1 ? 0.31 : 0.0007;   // across cells / within them
      bodies[k].y += 0.0003 * static_cast<double>(k % 4);
    }
    incremental.map(bodies);
    ImbCoupling fresh(nx, ny, ImbParameters{}, lbm::BoundaryY::kWalls);
    fresh.set_static_solid(wall);
    fresh.map(bodies);
    ASSERT_EQ(incremental.covered_cells(), fresh.covered_cells()) << "move " << move;
    lbm::FluidSolver a = fluid, b = fluid;
    incremental.map(bodies, a);
    fresh.map(bodies, b);
    ASSERT_TRUE(std::equal(a.covered().cells().begin(), a.covered().cells().end(),
                           b.covered().cells().begin(), b.covered().cells().end()))
        << "move " << move;
    std::vector<BodyLoad> loads_a, loads_b;
    a.stream_collide();
    incremental.collide(a, bodies, loads_a);
    a.finish_step();
    b.stream_collide();
    fresh.collide(b, bodies, loads_b);
    b.finish_step();
    for (std::size_t k = 0; k < bodies.size(); ++k) {
      ASSERT_EQ(loads_a[k].fx, loads_b[k].fx) << "move " << move << " body " << k;
      ASSERT_EQ(loads_a[k].fy, loads_b[k].fy) << "move " << move << " body " << k;
      ASSERT_EQ(loads_a[k].torque, loads_b[k].torque) << "move " << move << " body " << k;
    }
    ASSERT_EQ(a.post_collision_populations(), b.post_collision_populations()) << "move " << move;
    fluid = a;  // the next move starts from this step's flow
  }
}

TEST(ImbSolidFraction, TheMapWritesEveryCoveredCellsInputs) {
  // The coupling re-lays the fluid's covered cells without zeroing their inputs
  // (CoveredCells::Inputs::kWrittenByCaller) and must then write each one: a fluid whose slots
  // hold NaN beforehand gets the same fractions and solid velocities as a fresh one. Cells of
  // one body, of two (the touching disks) and of the static solid, alone and under a disk.
  const int nx = 40, ny = 20;
  lbm::CollisionParameters p;
  p.tau0 = 0.7;
  std::vector<std::uint32_t> wall;
  for (int y = 0; y < ny; ++y) wall.push_back(static_cast<std::uint32_t>(y * nx + 30));
  const std::vector<SolidBody> bodies = {{10.3, 6.2, 0.01, -0.002, 0.003, 4.1},
                                         {18.4, 6.9, -0.004, 0.001, -0.002, 4.2},
                                         {29.6, 12.3, 0.002, 0.003, 0.001, 3.3}};
  const auto mapped = [&](bool poisoned) {
    lbm::FluidSolver fluid(nx, ny, p, lbm::BoundaryY::kWalls);
    if (poisoned) {
      std::vector<std::uint32_t> all(static_cast<std::size_t>(nx) * ny);
      for (std::size_t c = 0; c < all.size(); ++c) all[c] = static_cast<std::uint32_t>(c);
      fluid.set_covered_cells(all);
      lbm::CoveredCells& covered = fluid.covered();
      for (double* v :
           {covered.solid_fraction(), covered.solid_velocity_x(), covered.solid_velocity_y()})
        std::fill(v, v + all.size(), std::numeric_limits<double>::quiet_NaN());
    }
    ImbCoupling imb(nx, ny, ImbParameters{}, lbm::BoundaryY::kWalls);
    imb.set_static_solid(wall);
    imb.map(bodies, fluid);
    const lbm::CoveredCells& covered = fluid.covered();
    const std::size_t n = covered.size();
    return std::vector<std::vector<double>>{
        {covered.solid_fraction(), covered.solid_fraction() + n},
        {covered.solid_velocity_x(), covered.solid_velocity_x() + n},
        {covered.solid_velocity_y(), covered.solid_velocity_y() + n}};
  };
  const auto fresh = mapped(false), poisoned = mapped(true);
  ASSERT_GT(fresh[0].size(), 100u);
  for (std::size_t field = 0; field < fresh.size(); ++field)
    for (std::size_t k = 0; k < fresh[field].size(); ++k)
      ASSERT_EQ(poisoned[field][k], fresh[field][k]) << "field " << field << " slot " << k;
}

}  // namespace
}  // namespace pf::imb
