// The cross-section that the 3D films draw beside the mid-plane (engine/lbm/pipe_mid_plane.hpp):
// NaN exactly on the cells outside the wall, and inside the speed |u| of that plane's cells,
// which for the axial power law of pipe_profile.hpp is its u_x (exact: the same numbers).
#include <gtest/gtest.h>

#include <cmath>

#include "engine/lbm/pipe_mid_plane.hpp"
#include "engine/lbm/pipe_profile.hpp"

namespace pf::lbm {
namespace {

TEST(PipeCrossSection, SpeedInsideTheWallAndNanOutside) {
  PipeLatticeParameters lattice;
  lattice.nx = 3;
  lattice.diameter = 12;
  const PipeFluidSolver solver(lattice, CollisionParameters{});
  PowerLawProfile profile;
  profile.centreline_velocity = 0.05;
  PipeMacroscopic fields;
  pipe_power_law_fields(profile, solver, fields);
  // A swirl on plane 1 only, so that the section must be the plane asked for.
  const int n = solver.n(), nx = lattice.nx;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j) fields.uz[(std::size_t(k) * n + j) * nx + 1] = 0.01;

  std::vector<double> speed;
  pipe_cross_section(solver, fields, 1, speed);
  const int side = n - 2;
  ASSERT_EQ(speed.size(), std::size_t(side) * side);
  int inside = 0;
  for (int j = 1; j <= side; ++j) {
    for (int k = 1; k <= side; ++k) {
      const double s = speed[std::size_t(j - 1) * side + (k - 1)];
      if (!solver.is_fluid(j, k)) {
        EXPECT_TRUE(std::isnan(s)) << j << ", " << k;
        continue;
      }
      ++inside;
      const double ux = fields.ux[(std::size_t(k) * n + j) * nx + 1];
      EXPECT_DOUBLE_EQ(s, std::sqrt(ux * ux + 0.01 * 0.01)) << j << ", " << k;
    }
  }
  EXPECT_EQ(static_cast<std::size_t>(inside) * nx, solver.fluid_cells());
}

}  // namespace
}  // namespace pf::lbm
