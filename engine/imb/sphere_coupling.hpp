// SphereCoupling: the immersed moving boundary method of Noble & Torczynski
// (1998) between the D3Q19 fluid of the 3D pipe (PipeFluidSolver) and rigid
// spheres (docs/method.md section 5, "Spheres in the 3D pipe"): the 3D counterpart of
// ImbCoupling, with the same weighting B(eps, tau), solid term and load sums.
// Lattice units throughout: cells, steps; cell (x, j, k) spans
// [x, x + 1] x [j, j + 1] x [k, k + 1] in global coordinates, x along the
// (periodic) axis.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "engine/imb/imb_coupling.hpp"
#include "engine/lbm/pipe_fluid_solver.hpp"

namespace pf::imb {

using Vec3 = std::array<double, 3>;

// A rigid sphere as the coupling sees it (lattice units: cells, cells/step,
// rad/step). Periodic along x: a centre anywhere on the axis is wrapped
// (with the lattice's closed_ends, nothing is wrapped).
struct SolidSphere {
  Vec3 centre{};
  Vec3 velocity{};
  Vec3 angular_velocity{};
  double radius = 0;
};

// Hydrodynamic force and torque (about the centre) on a sphere over one step.
struct SphereLoad {
  Vec3 force{};
  Vec3 torque{};
};

struct SphereImbParameters {
  Weighting weighting = Weighting::kNobleTorczynski;
  SolidVelocity solid_velocity = SolidVelocity::kWithRotation;
};

class SphereCoupling {
 public:
  // For this rank's slab of `fluid` (which must outlive the coupling).
  SphereCoupling(const lbm::PipeFluidSolver& fluid, const SphereImbParameters& parameters = {});

  // The solid fraction of every fluid cell of this slab that the spheres
  // touch (sphere_cell_fraction, summed over spheres, clipped at 1). A sphere
  // that has not moved keeps its cells from the previous call. Spheres must
  // be smaller than the box across (diameter below nx, and below n in a
  // periodic box); cells outside the round pipe's wall are left out.
  void map(std::span<const SolidSphere> spheres);

  // One coupled step: capture_streamed(), fluid.step(), collide(). Collective
  // over the ranks. Returns the fluid's step totals (mass and momentum before
  // the solid term; the term conserves mass).
  lbm::PipeStepTotals step(lbm::PipeFluidSolver& fluid, std::span<const SolidSphere> spheres,
                           std::vector<SphereLoad>& loads);

  // Before fluid.step(), and after its body acceleration for the step is set
  // (u carries Guo's half-force shift): the populations, moments and tau each
  // covered cell's collision will start from. tau is the LES tau* from tau0;
  // a per-cell relaxation (a wall model) would have to be passed in here.
  void capture_streamed(const lbm::PipeFluidSolver& fluid);
  // After fluid.step(): blends the solid term into each covered cell's
  // collided populations, refills the ghost planes and returns each sphere's
  // load, summed per plane in cell order and then over the planes in global
  // order (axis_totals): the same bits on any number of threads and ranks.
  // Collective over the ranks.
  void collide(lbm::PipeFluidSolver& fluid, std::span<const SolidSphere> spheres,
               std::vector<SphereLoad>& loads);

  // Sets u = (1 - eps) u + eps u_s in every covered cell of the last map(),
  // u_s the spheres' fraction-weighted centre velocity (as ImbCoupling's):
  // an initial fluid that moves with the spheres where they are. The spans
  // are indexed as PipeLattice::index (PipeMacroscopic's fields).
  void blend_solid_velocity(std::span<const SolidSphere> spheres, std::span<double> ux,
                            std::span<double> uy, std::span<double> uz) const;

  // The covered cells of this slab (increasing local index) and their solid fraction.
  std::span<const std::size_t> covered_cells() const { return cells_; }
  std::span<const double> covered_fractions() const { return fraction_; }
  const SphereImbParameters& parameters() const { return parameters_; }

 private:
  struct Cover {
    std::size_t cell;  // local index
    int sphere;
    double fraction;
    Vec3 offset;  // from the sphere's centre to the cell's centre (minimum image)
  };
  struct SphereGeometry {
    bool mapped = false;
    Vec3 centre{};
    double radius = 0;
    std::vector<Cover> covers;
  };
  void trace(const SolidSphere& sphere, int index, std::vector<Cover>& covers) const;
  void merge();

  const lbm::PipeFluidSolver& fluid_;
  SphereImbParameters parameters_;
  int global_nx_, n_;
  bool periodic_cross_section_;
  std::vector<SphereGeometry> geometry_;
  std::vector<Cover> covers_;              // sorted by (cell, sphere)
  std::vector<std::size_t> cell_starts_;   // covers_[cell_starts_[k] .. cell_starts_[k + 1]) share cells_[k]
  std::vector<std::size_t> cells_;
  std::vector<double> fraction_;           // per covered cell, clipped at 1
  // capture_streamed(): per covered cell, kQ populations, rho, u and tau.
  std::vector<double> streamed_, rho_, tau_;
  std::vector<Vec3> u_;
  std::vector<Vec3> exchange_;             // collide(): momentum the solid term gave each cell
  bool captured_ = false;
};

}  // namespace pf::imb
