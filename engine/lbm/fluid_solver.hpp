// FluidSolver: the D2Q9 fluid on a periodic channel with bounce-back walls,
// advanced by one fused stream-collide kernel (OpenMP over rows), pull or AA.
#pragma once

#include <span>
#include <vector>

#include "engine/lbm/collision.hpp"
#include "engine/lbm/covered_cells.hpp"
#include "engine/lbm/lbm_field.hpp"
#include "engine/lbm/streaming.hpp"

namespace pf::lbm {

// Sums and extremes the kernel reduces while it runs, used by the blow-up
// guard and the bulk-velocity drive at no extra memory traffic.
struct FluidStepTotals {
  double mass = 0;
  double momentum_x = 0;
  double momentum_y = 0;
  double max_speed2 = 0;  // max |u|^2 over cells (lattice units)
};

// Density and velocity of every cell (lattice units, SoA, index y * nx + x).
struct MacroscopicFields {
  std::vector<double> rho;
  std::vector<double> ux;
  std::vector<double> uy;
};

class FluidSolver {
 public:
  FluidSolver(int nx, int ny, const CollisionParameters& collision,
              BoundaryY boundary = BoundaryY::kWalls,
              StreamingScheme streaming = StreamingScheme::kAa,
              PopulationPrecision precision = PopulationPrecision::kFloat64);

  int nx() const;
  int ny() const;
  std::size_t cells() const;
  PopulationPrecision precision() const { return precision_; }
  const CollisionParameters& collision() const { return collision_; }
  BoundaryY boundary() const { return boundary_; }
  StreamingScheme streaming() const { return streaming_; }

  // Cells (y * nx + x, increasing) that every following stream_collide()
  // collides as partially saturated cells, until the next call: covered()
  // holds their solid fractions and velocities (all 0 after this call unless
  // inputs says the caller writes them all, as a coupling does) and the
  // momentum their solid term gave the fluid.
  void set_covered_cells(std::span<const std::uint32_t> cells,
                         CoveredCells::Inputs inputs = CoveredCells::Inputs::kZeroed) {
    covered_.assign(nx(), ny(), cells, inputs);
  }
  CoveredCells& covered() { return covered_; }
  const CoveredCells& covered() const { return covered_; }

  // Body-force acceleration (lattice units), applied with Guo forcing.
  void set_body_acceleration(double gx, double gy);
  double body_acceleration_x() const { return accel_x_; }
  double body_acceleration_y() const { return accel_y_; }

  // Slip walls only: the wall model's stress on the first and last rows as an
  // extra x acceleration per column (lattice units, -u_tau^2 sgn u over one
  // cell), applied with the body force until set again.
  void set_wall_acceleration(std::span<const double> bottom, std::span<const double> top);
  // The x acceleration cell (x, y) is forced with: body force plus wall stress.
  double acceleration_x_at(int x, int y) const;

  // f = f_eq(rho, u) in every cell (docs/method.md section 6).
  void initialize_equilibrium(std::span<const double> rho, std::span<const double> ux,
                              std::span<const double> uy);

  // Streams the current post-collision state and collides every cell, the
  // covered cells with their solid term; finish_step() makes the result
  // current. A coupling reads the covered cells' momentum between the two.
  FluidStepTotals stream_collide();
  void finish_step();
  // stream_collide() then finish_step(): a fluid-only step.
  FluidStepTotals step();
  // One stream_collide() in two parts, for a time step that runs the particles' work beside
  // the fluid's free rows: collide_covered_rows() collides every row that holds a covered cell,
  // on the threads of its own parallel region, and returns their totals (a coupling may then
  // read their momentum); collide_free_rows() collides every other row on the calling thread.
  // Each part once, one after the other, in either order; while the free rows run, another
  // thread may read the covered cells' inputs and momentum, but nothing else of the fluid (the
  // pass writes populations in place under AA) and must not map the covered cells anew. Then
  // row_pass_totals() sums the rows as stream_collide() returns them, bit for bit, and
  // finish_step() follows.
  FluidStepTotals collide_covered_rows();
  void collide_free_rows();
  FluidStepTotals row_pass_totals() const;

  // Per-row base relaxation time (molecular plus a wall model's eddy
  // viscosity): row y relaxes towards tau0[y], with the LES on top. Every row
  // starts at collision().tau0. Each value must exceed 1/2.
  void set_row_relaxation(std::span<const double> tau0);
  std::span<const double> row_relaxation() const { return row_tau0_; }

  // Per-row sums of the last pass, whole or in parts (mass and momentum of the
  // streamed moments, before the covered cells' solid term).
  std::span<const FluidStepTotals> row_totals() const { return row_totals_; }

  // The populations arriving at (x, y) that the next collision starts from.
  void streamed_populations(int x, int y, double (&f)[kQ]) const;

  // The current post-collision populations in the pull kernel's layout
  // (LbmField: population i of cell (x, y), before it streams, at
  // i * cells + y * nx + x), whatever the scheme and precision: for
  // comparisons. The float64 lattice itself where it is in that layout, else
  // reordered (and widened) into scratch.
  std::span<const double> post_collision_populations(std::vector<double>& scratch) const;
  std::vector<double> post_collision_populations() const;
  std::size_t population_count() const;
  // Replaces the state by post-collision populations in that layout (rounded
  // to the storage precision).
  void restore_post_collision_populations(std::vector<double> populations);
  // The state exactly as stored, in the same layout, for checkpoints: the
  // populations under float64 storage, f_i - w_i under float32 (each value a
  // float32 widened to double, so that a restart is bit for bit).
  std::span<const double> stored_populations(std::vector<double>& scratch) const;
  void restore_stored_populations(std::vector<double> stored);

  // The streamwise velocity of row y that the next collision will see, with
  // the body force's half shift but not the wall stress's (which is computed
  // from it). One value per column.
  void streamed_row_velocity_x(int y, std::vector<double>& ux) const;

  // The fluid state the next step's collision will see: streamed moments with
  // the Guo half-force shift. A separate pass, for output intervals only.
  void compute_macroscopic(MacroscopicFields& out) const;

 private:
  bool float32() const { return precision_ == PopulationPrecision::kFloat32; }
  // f(lattice) on the lattice of this precision.
  template <class F>
  void with_lattice(F&& f) {
    if (float32()) {
      f(lattice32_);
    } else {
      f(lattice_);
    }
  }
  template <class F>
  void with_lattice(F&& f) const {
    if (float32()) {
      f(lattice32_);
    } else {
      f(lattice_);
    }
  }
  // The rows of the step's pass that stream_collide() (kAll) and its two parts collide.
  enum class RowSet { kAll, kCovered, kFree };
  void collide_rows(RowSet set);
  template <class Real>
  void collide_rows_on(BasicLbmField<Real>& lattice, BasicLbmField<Real>& next, RowSet set);
  void check_population_count(std::size_t n, const char* caller) const;

  CollisionParameters collision_;
  BoundaryY boundary_;
  StreamingScheme streaming_;
  PopulationPrecision precision_;
  double accel_x_ = 0;
  double accel_y_ = 0;
  // The current state. Pull: post-collision, in the LbmField layout. AA: the
  // same after an even number of passes; after an odd number it holds the
  // streamed populations, f_i(x, y) in the opposite direction's slot of (x, y).
  // Only the pair of the storage precision is allocated.
  LbmField lattice_;
  LbmField next_;  // pull only: the second lattice
  LbmField32 lattice32_, next32_;
  bool streamed_in_place_ = false;  // AA: the lattice holds streamed populations
  std::vector<double> row_tau0_;
  std::vector<RowRelaxation> rows_;  // row_tau0_ with 1/tau0, as the kernel reads it
  CoveredCells covered_;
  std::vector<double> wall_ax_bottom_, wall_ax_top_;
  std::vector<FluidStepTotals> row_totals_;
  // Scratch of collide_rows(): a row set, and the cost of its rows before each.
  std::vector<int> set_rows_;
  std::vector<std::size_t> set_cost_below_;
};

}  // namespace pf::lbm
