// The closed settling box (settling_box.hpp) on a small lattice: a sphere
// released at rest on the box's axis falls (along -x, the lattice's axis),
// stays on the axis (the set-up is symmetric: drift below 1e-9 of a cell),
// and the fluid's mass stays conserved to round-off with the IMB's solid term
// on (relative drift below 1e-12; half-way bounce-back on all six faces and a
// solid term that conserves each cell's mass). A sphere outside the box is
// refused with a message.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "engine/sim/settling_box.hpp"

namespace pf::sim {
namespace {

SettlingBoxConfig small_box() {
  SettlingBoxConfig c;
  c.width_cells = 12;
  c.height_cells = 20;
  c.dx_m = 1e-3;
  c.dt_s = 1e-3;
  c.fluid_density_kg_m3 = 1000;
  c.viscosity_m2_s = 1e-4;  // tau = 0.8
  return c;
}

TEST(SettlingBox, SphereFallsOnTheAxisAndMassIsConserved) {
  const SettlingBoxConfig config = small_box();
  const SettlingBoxWalls walls = settling_box_walls(config);
  EXPECT_DOUBLE_EQ(walls.side_low_m, 1e-3);
  EXPECT_DOUBLE_EQ(walls.side_high_m, 13e-3);
  EXPECT_DOUBLE_EQ(walls.top_m, 20e-3);
  dem::Sphere sphere = dem::make_sphere(1, 2e-3, 1500);
  sphere.position_m = {12e-3, walls.centre_yz_m(), walls.centre_yz_m()};
  SettlingBox box(config, {sphere});
  EXPECT_DOUBLE_EQ(box.fluid().collision().tau0, 0.8);
  double mass0 = 0;
  for (int s = 0; s < 150; ++s) {
    box.step();
    if (s == 0) mass0 = box.last_totals().mass;
  }
  const dem::Sphere& p = box.spheres().spheres()[0];
  EXPECT_LT(p.velocity_m_s.x(), 0.0);
  EXPECT_LT(p.position_m.x(), 12e-3);
  EXPECT_NEAR(p.position_m.y(), walls.centre_yz_m(), 1e-12);
  EXPECT_NEAR(p.position_m.z(), walls.centre_yz_m(), 1e-12);
  // The fluid pushes back: the load opposes the fall.
  EXPECT_GT(box.last_loads()[0].force[0], 0.0);
  EXPECT_LT(std::abs(box.last_totals().mass / mass0 - 1.0), 1e-12);
}

TEST(SettlingBox, SphereOutsideTheBoxIsRefused) {
  const SettlingBoxConfig config = small_box();
  dem::Sphere sphere = dem::make_sphere(1, 2e-3, 1500);
  sphere.position_m = {12e-3, 0.5e-3, 7e-3};  // through the side wall at y = 1 mm
  EXPECT_THROW(SettlingBox(config, {sphere}), std::invalid_argument);
}

}  // namespace
}  // namespace pf::sim
