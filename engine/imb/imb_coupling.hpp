// ImbCoupling: the immersed moving boundary method of Noble & Torczynski (1998)
// between the D2Q9 fluid and rigid disks (docs/method.md section 5). Lattice units
// throughout; the time loop converts to and from SI through UnitConverter.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "engine/lbm/fluid_solver.hpp"

namespace pf::imb {

// The weight B of the solid term: Noble & Torczynski's, or B = eps (lbm::SolidWeighting).
using Weighting = lbm::SolidWeighting;

enum class SolidVelocity {
  kCentre,        // u_s = particle centre velocity (the study's choice)
  kWithRotation,  // u_s = v + omega x (x - x_p)
};

// The share of the contact radius that the fluid sees (docs/method.md
// section 5, "Disk for sphere"): a disk of radius sqrt(2/3) R fills the same
// fraction of its square (2R)^2 as a sphere of radius R fills of its cube
// (2R)^3, so a row or bed of touching disks is as porous as the row or bed of
// spheres it stands for, and water passes between and under them as it does
// round a sphere's sides.
inline constexpr double kSphereEquivalentRadiusRatio = 0.81649658092772603;  // sqrt(2/3)

struct ImbParameters {
  Weighting weighting = Weighting::kNobleTorczynski;
  // A rolling body's surface moves with v + omega x r: only then does the
  // fluid's torque depend on the spin (tests/engine/imb/rotating_disk_test.cpp).
  SolidVelocity solid_velocity = SolidVelocity::kWithRotation;
  double hydrodynamic_radius_ratio = kSphereEquivalentRadiusRatio;  // r_h / R, in (0, 1]
  // A body keeps the cells and fractions of its last trace until its centre has moved this far
  // from where it was traced (cells; its solid velocity follows it every step either way).
  // 0: every move is traced, exactly. A slow bed's beads move a thousandth of a cell a step.
  double remap_distance = 0.0;
};

// A rigid disk as the coupling sees it (lattice units: cells, cells/step).
struct SolidBody {
  double x = 0, y = 0;
  double vx = 0, vy = 0;
  double omega = 0;  // counter-clockwise, rad/step
  double radius = 0;
};

// Where a body's cells and fractions were last traced (lattice units): with remap_distance
// the map lags the body, and a restart must trace it where the run did.
struct TracedPosition {
  double x = 0, y = 0;
};

// Hydrodynamic force and torque on a body over one step (lattice units).
struct BodyLoad {
  double fx = 0, fy = 0;
  double torque = 0;
};

// Weight of the solid collision term for a cell with solid fraction eps.
inline double imb_weight(Weighting weighting, double solid_fraction, double tau) {
  return lbm::solid_weight(weighting, solid_fraction, tau);
}

class ImbCoupling {
 public:
  ImbCoupling(int nx, int ny, const ImbParameters& parameters, lbm::BoundaryY boundary);

  // Fixed obstacles (Noble & Torczynski's static solid): cells covered with
  // eps = 1 and u_s = 0 that belong to no body, merged into every map() and
  // whose loads go to nobody (the closed box's end walls, pipe.ends: walls).
  void set_static_solid(std::span<const std::uint32_t> cells);

  // Phase 1 of the step: solid fraction of every cell the bodies touch
  // (exact circle-square areas, summed over bodies and the static solid,
  // clipped at 1). A body keeps its cell geometry from the previous call
  // while it has not moved; one that moved recomputes only the areas of its
  // ring of cut cells (its interior cells are 1 exactly). The list of covered
  // cells changes only where a cell gains its first cover or loses its last,
  // and is then edited in one linear pass: no sort over the bed's covers.
  void map(std::span<const SolidBody> bodies);
  // The same, and hands the fluid the covered cells with each one's solid
  // fraction and solid velocity (the fraction-weighted mean of the bodies'
  // surface velocities there), for its next stream_collide(). Call it
  // whenever a body moved or changed its velocity.
  void map(std::span<const SolidBody> bodies, lbm::FluidSolver& fluid);
  // Each body's last traced position, in body order (a checkpoint's), and a restart's map from
  // them: every body traced afresh at its given position (bodies_at_traces: the bodies with
  // those positions), as the uninterrupted run last traced it.
  std::vector<TracedPosition> traced_positions() const;
  void restore_traces(std::span<const SolidBody> bodies_at_traces, lbm::FluidSolver& fluid);
  // Whether map() traces this many moved bodies on the threads of its own
  // parallel loop (a few bodies are traced faster by one thread).
  static bool traces_in_parallel(std::size_t bodies) { return bodies > kParallelTraceBodies; }

  // After FluidSolver::stream_collide() (or its covered rows), which collided the covered cells
  // with the Noble-Torczynski solid term (lbm::CoveredCells,
  // docs/method.md section 5): each body's load, the opposite of the
  // momentum the solid term gave the fluid in its cells, shared by fraction.
  // The bodies must be those of the last map(bodies, fluid); a velocity that
  // changed since (the spin under SolidVelocity::kWithRotation) is refused,
  // as the fluid collided with the mapped one.
  void collide(const lbm::FluidSolver& fluid, std::span<const SolidBody> bodies,
               std::vector<BodyLoad>& loads) const;

  // Sets u = (1 - eps) u + eps u_s in every covered cell (u_s the bodies'
  // fraction-weighted centre velocity): an initial fluid that moves with the
  // particles where they are.
  void blend_solid_velocity(std::span<const SolidBody> bodies, std::span<double> ux,
                            std::span<double> uy) const;

  std::span<const double> solid_fraction() const { return solid_fraction_; }
  std::size_t covered_cells() const { return cells_.size(); }
  const ImbParameters& parameters() const { return parameters_; }

 private:
  // Measured 2026-12-17: tracing the validation's five beads on two threads
  // made the mapping about 25% slower than on one.
  static constexpr std::size_t kParallelTraceBodies = 32;

  // One body's share of one cell; rx, ry from the body centre to the cell
  // centre (minimum image across the periodic seam).
  struct Cover {
    std::uint32_t cell;
    double fraction;
    double rx, ry;
  };
  // A body's covers as last mapped, in increasing cell order: the order in
  // which its loads are summed, whatever the other bodies do.
  struct BodyGeometry {
    bool mapped = false;
    double x = 0, y = 0, radius = 0;
    std::vector<Cover> covers;
  };
  static constexpr std::uint32_t kNoSlot = 0xffffffffu;

  void trace_body(const SolidBody& body, std::vector<Cover>& covers) const;
  // Every cell's cover count and the covered list from nothing (a new set of
  // bodies, or a new static solid).
  void rebuild_covered_cells();
  // The covered list after the bodies flagged in cells_changed_ swapped
  // their covers for fresh ones (the old ones in traced_).
  void update_covered_cells();
  // Traces the moved bodies and edits the covered list; false when nothing moved.
  bool update_geometry(std::span<const SolidBody> bodies);
  // The slots' numbering after cells entered or left the list (entering_, leaving_).
  void renumber_covered_cells();
  // The slots of the cells with more than one cover, after the covers changed.
  void collect_shared_slots();
  // Each covered cell's fractions, summed over the static solid and then the
  // bodies in index order (the same sums for any history of moves), and, given
  // the fluid's covered cells, their solid fractions and velocities.
  void write_cells(std::span<const SolidBody> bodies, lbm::CoveredCells* fluid_cells);
  // A cover's slot in cells_.
  std::uint32_t slot(const Cover& cover) const { return slot_of_[cover.cell]; }

  int nx_, ny_;
  ImbParameters parameters_;
  lbm::BoundaryY boundary_;
  std::vector<BodyGeometry> geometry_;
  std::vector<std::uint32_t> static_cells_;  // set_static_solid(), increasing
  bool static_changed_ = false;              // set_static_solid() since the last map
  // Dense over the lattice.
  std::vector<std::uint32_t> cover_count_;   // covers in each cell: bodies and the static solid
  std::vector<std::uint32_t> slot_of_;       // a covered cell's index in cells_, else kNoSlot
  std::vector<double> solid_fraction_;       // clipped at 1
  // Per covered cell (slot).
  std::vector<std::uint32_t> cells_;         // the covered cells, increasing
  std::vector<double> covered_fraction_;     // the covers' fractions summed, unclipped
  std::vector<std::uint32_t> shared_slots_;  // slots of cells with more than one cover
  std::size_t generation_ = 0;               // bumps whenever cells_ changes
  // Scratch of map().
  std::vector<std::vector<Cover>> traced_;   // each body's fresh covers, then its old ones
  std::vector<char> cells_changed_;          // per body
  std::vector<std::uint32_t> entering_, leaving_, edited_cells_;
  const lbm::FluidSolver* covered_by_ = nullptr;  // the fluid told about cells_
  std::size_t covered_generation_ = 0;
  // The bodies' velocities as the last map(bodies, fluid) handed them over.
  struct Motion {
    double vx, vy, omega;
  };
  std::vector<Motion> mapped_motion_;
};

}  // namespace pf::imb
