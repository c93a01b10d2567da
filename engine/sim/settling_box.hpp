// SettlingBox: spheres settling in a closed, fluid-filled box of square
// cross-section, as in the experiment of ten Cate et al. (2002): the D3Q19
// fluid of PipeFluidSolver with the square duct's cross-section and closed
// ends (half-way bounce-back on all six faces, docs/method.md section 9), DEM
// spheres on the box's six plane walls, coupled by the 3D immersed moving
// boundary (sphere_coupling.hpp) in the order of PipeSimulation::step().
//
// Gravity acts along -x, the lattice's axis: the box's long side (the height)
// is the axis, whose end walls are the planes that the slabs close
// (PipeLatticeParameters::closed_ends), and its square cross-section is the
// duct's, so no new lattice layout is needed. The fluid carries no body force:
// the spheres' submerged weight (m - rho_f V) g is the DEM's gravity, and the
// hydrostatic pressure it stands for would only shift the fluid's pressure.
//
// An engine-level configuration for the validation tests; there is no scene
// key for it (docs/validation.md, "Settling sphere, ten Cate et al. 2002").
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "engine/core/units.hpp"
#include "engine/dem/sphere.hpp"
#include "engine/dem/sphere_system.hpp"
#include "engine/imb/sphere_coupling.hpp"
#include "engine/lbm/pipe_fluid_solver.hpp"

namespace pf::sim {

struct SettlingBoxConfig {
  int width_cells = 60;   // fluid cells across y and across z
  int height_cells = 96;  // fluid cells along x (gravity -x)
  double dx_m = 1e-3;
  double dt_s = 1e-3;
  double fluid_density_kg_m3 = 1000;
  double viscosity_m2_s = 1e-6;  // kinematic
  lbm::CollisionOperator collision = lbm::CollisionOperator::kRegularized;
  double gravity_m_s2 = 9.81;  // its magnitude, along -x
  dem::ContactParameters contact;
  double time_step_fraction = 1.0 / 20.0;  // DEM substep over the contact period
  imb::SphereImbParameters coupling;
};

// Where the box's walls lie in the lattice's frame (SI): the bottom at x = 0,
// the top at x = height_cells dx, the sides at y, z = dx and (width_cells + 1) dx
// (one layer of solid cells surrounds the duct).
struct SettlingBoxWalls {
  double bottom_m = 0, top_m = 0;
  double side_low_m = 0, side_high_m = 0;
  double centre_yz_m() const { return 0.5 * (side_low_m + side_high_m); }
};
SettlingBoxWalls settling_box_walls(const SettlingBoxConfig& config);

class SettlingBox {
 public:
  // The spheres' positions in the lattice's frame (settling_box_walls). Throws
  // std::invalid_argument with every problem of the DEM setup.
  SettlingBox(const SettlingBoxConfig& config, std::vector<dem::Sphere> spheres);
  // The coupling keeps the fluid's address.
  SettlingBox(const SettlingBox&) = delete;
  SettlingBox& operator=(const SettlingBox&) = delete;

  // Map the spheres; stream, collide and blend the solid term; the spheres'
  // DEM over the step under the loads just summed, subcycled.
  void step();

  long step_count() const { return step_count_; }
  double time_s() const { return units_.time_to_si(static_cast<double>(step_count_)); }
  const UnitConverter& units() const { return units_; }
  const lbm::PipeFluidSolver& fluid() const { return fluid_; }
  const dem::SphereSystem& spheres() const { return spheres_; }
  // Lattice units (units().force_to_si converts).
  std::span<const imb::SphereLoad> last_loads() const { return loads_; }
  // The fluid's totals of the last step (mass and momentum before the solid term).
  const lbm::PipeStepTotals& last_totals() const { return totals_; }

 private:
  UnitConverter units_;
  lbm::PipeFluidSolver fluid_;
  dem::SphereSystem spheres_;
  imb::SphereCoupling coupling_;
  std::vector<imb::SolidSphere> solids_;
  std::vector<imb::SphereLoad> loads_;
  lbm::PipeStepTotals totals_;
  long step_count_ = 0;
};

}  // namespace pf::sim
