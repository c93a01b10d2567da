// PipeFluidSolver: the D3Q19 fluid of the 3D pipe (docs/method.md section 9):
// periodic along the axis x, inside a round wall with interpolated bounce-back
// (or a periodic box, for verification), advanced by a fused stream-collide
// kernel with the lattice-generic operators of lattice_collision.hpp (OpenMP
// over the cross-section's layers of rows along x), pulling between two
// lattices or in place in one (the AA pattern, streaming.hpp).
// The lattice may be one slab of x-planes of a pipe split over ranks
// (engine/core/axis_slabs.hpp): the populations that stream across a cut
// arrive in ghost planes, and every total is summed plane by plane in global
// plane order, so that a run gives the same bits on any number of ranks and
// threads.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <variant>
#include <vector>

#include "engine/core/axis_slabs.hpp"
#include "engine/lbm/collision.hpp"
#include "engine/lbm/d3q19.hpp"
#include "engine/lbm/pipe_lattice.hpp"
#include "engine/lbm/population_storage.hpp"
#include "engine/lbm/pipe_wall_model.hpp"
#include "engine/lbm/round_pipe_wall.hpp"
#include "engine/lbm/streaming.hpp"

namespace pf::lbm {

// What bounds the cross-section: the round pipe wall, nothing (periodic in
// y and z, for the Taylor-Green box) or a square duct's flat walls (the
// settling box, round_pipe_wall.hpp).
enum class CrossSectionBoundary { kRoundPipe, kPeriodic, kSquareDuct };

// How a link that crosses the round wall returns its population:
// kInterpolated is Bouzidi et al.'s linear rule; kStaircase the half-way
// bounce-back on the voxelised circle (the first-order wall, for comparison).
enum class WallRule { kInterpolated, kStaircase };

struct PipeLatticeParameters {
  int nx = 4;  // cells along the whole axis (over all ranks)
  CrossSectionBoundary boundary = CrossSectionBoundary::kRoundPipe;
  double diameter = 16;  // kRoundPipe: the circle's diameter, lattice units
  int box_cells = 16;    // kPeriodic, kSquareDuct: fluid cells along y and z
  // Walls at x = 0 and x = nx instead of the period (half-way bounce-back on
  // the first and last rank's outer planes): with kSquareDuct a closed box.
  bool closed_ends = false;
  WallRule wall = WallRule::kInterpolated;
  // Interpolated bounce-back gains or loses a little mass at every wall link;
  // with this on the difference against half-way bounce-back is taken from the
  // cell's rest population, so the lattice keeps its mass to round-off
  // (docs/method.md section 9).
  bool conserve_mass = true;
  // How the populations are stored (population_storage.hpp); the arithmetic
  // is float64 either way.
  PopulationPrecision precision = PopulationPrecision::kFloat64;
  // kPull: two lattices; kAa: one, the AA pattern's alternating neighbour and
  // local passes (docs/method.md section 9). The same bits either way.
  StreamingScheme streaming = StreamingScheme::kPull;
};

// Sums over the fluid cells of one stream_collide() on all ranks, reduced in a fixed order.
struct PipeStepTotals {
  double mass = 0;
  std::array<double, 3> momentum{};
  double max_speed2 = 0;
};

// Density and velocity of every cell (lattice units, index as PipeLattice::index);
// solid cells read rho = 0, u = 0.
struct PipeMacroscopic {
  std::vector<double> rho, ux, uy, uz;
};

class PipeFluidSolver {
 public:
  // This rank's slab of the lattice; `comm` must outlive the solver.
  PipeFluidSolver(const PipeLatticeParameters& lattice, const CollisionParameters& collision,
                  SlabCommunicator& comm = single_rank());

  int nx() const { return slab_.planes; }  // this rank's planes
  int n() const { return section_.n; }  // cells along y and z
  const AxisSlab& slab() const { return slab_; }
  SlabCommunicator& communicator() const { return comm_; }
  std::size_t cells() const { return std::size_t(nx()) * n() * n(); }  // this rank's
  // Cell (x, j, k) of this rank's slab, as BasicPipeLattice::index.
  std::size_t index(int x, int j, int k) const { return (std::size_t(k) * n() + j) * nx() + x; }
  PopulationPrecision precision() const { return lattice_.precision; }
  StreamingScheme streaming() const { return lattice_.streaming; }
  // AA only: the last step was a neighbour pass, so the lattice holds the
  // streamed layout (each post-collision population in the slot the next
  // local pass reads it from) rather than the pull layout.
  bool streamed_in_place() const { return streamed_in_place_; }
  std::size_t fluid_cells() const { return fluid_rows_.size() * std::size_t(nx()); }
  std::size_t global_fluid_cells() const { return fluid_rows_.size() * std::size_t(slab_.global_planes); }
  const PipeLatticeParameters& lattice() const { return lattice_; }
  const CollisionParameters& collision() const { return collision_; }
  const PipeCrossSection& cross_section() const { return section_; }
  bool is_fluid(int j, int k) const { return fluid_[std::size_t(k) * n() + j] != 0; }
  std::span<const WallLink> wall_links() const { return links_; }

  void set_body_acceleration(const std::array<double, 3>& g) { accel_ = g; }

  // A near-wall model's hooks (pipe_wall_model.hpp), all off by default:
  // - the base relaxation time of every cross-section cell (index k n + j,
  //   cells outside the pipe ignored; each above 1/2), with the LES on top;
  void set_cell_relaxation(std::span<const double> tau0);
  // The base relaxation time the kernel starts a fluid cell's collision from
  // (tau0, or the near-wall model's value for its row); the LES acts on top.
  double base_relaxation(std::size_t cell) const;
  // - radial bins (the bin of each cross-section cell, -1 for none): every
  //   step() then also sums each bin's mass and axial momentum over its cells
  //   of the whole pipe, plane by plane in global plane order like the totals;
  void set_radial_bins(std::span<const int> bin_of_cell, int bins);
  std::span<const double> bin_mass() const { return bin_mass_; }
  std::span<const double> bin_momentum_x() const { return bin_momentum_x_; }
  // - a wall function (null: off): each cell with wall links then sees a wall
  //   that moves with its own last wall-parallel velocity (no shear at the
  //   wall) and takes the wall law's stress as a force (pipe_wall_model.hpp).
  //   It must outlive the solver or the next call.
  void set_wall_function(const PipeWallFunction* wall_function) { wall_function_ = wall_function; }
  const std::array<double, 3>& body_acceleration() const { return accel_; }

  // f = f_eq(rho, u) in every cell of this rank; the spans are indexed as PipeLattice::index.
  void initialize_equilibrium(std::span<const double> rho, std::span<const double> ux,
                              std::span<const double> uy, std::span<const double> uz);

  // Streams and collides the current field into the next one, then swaps and
  // exchanges the ghost planes (collective over the ranks); under AA one pass
  // in the one lattice, then the exchange that pass needs.
  PipeStepTotals step();

  // Fills the ghost planes from the neighbouring ranks' current populations
  // (in the streamed layout: returns the ghost planes' populations to their
  // owners); call it (on every rank) after writing current() or
  // set_cell_populations().
  void exchange_halo();

  // The state the next collision sees: streamed moments with Guo's half-force shift.
  void compute_macroscopic(PipeMacroscopic& out) const;

  // The populations the next collision of fluid cell `cell` (this rank's
  // index, as PipeLattice::index) starts from: the pull of step() with its
  // wall weights and mass correction, read from current() and the ghost
  // planes. The 3D IMB (engine/imb/sphere_coupling.hpp) takes them before
  // step() for the cells its spheres cover.
  void streamed_populations(std::size_t cell, double (&f)[D3Q19::kQ]) const;

  // Cell `cell`'s current populations as the arithmetic sees them (float32
  // storage widened back to f_i, exactly), and their replacement, rounded
  // once to the storage type: the 3D IMB's read and write of the cells its
  // spheres cover. After writing, call exchange_halo().
  void cell_populations(std::size_t cell, double (&f)[D3Q19::kQ]) const;
  void set_cell_populations(std::size_t cell, const double (&f)[D3Q19::kQ]);

  // The float64 lattice itself, for tests that read or write it directly;
  // under float32 storage or in the streamed layout these throw.
  const PipeLattice& current() const;
  PipeLattice& current();
  // This rank's current populations exactly as stored, direction by direction
  // without padding (19 x cells()): f_i under float64, f_i - w_i under float32
  // (each a float widened exactly), for checkpoints and bit comparisons; in
  // the pull layout whatever the scheme and pass.
  std::vector<double> stored_populations() const;
  // Replaces them (rounded to the storage type: exact for values that
  // stored_populations() gave) and exchanges the ghost planes (collective).
  // Under AA the next step is then a neighbour pass.
  void restore_stored_populations(std::span<const double> stored);

 private:
  // Where population i of a row's cells comes from: a f_in(dir1, row1, x + shift1)
  // + b f_in(dir2, row2, x + shift2); a plain pull is a = 1, b = 0.
  struct Pull {
    int dir1, row1, shift1;
    double a;
    int dir2, row2, shift2;
    double b;
  };
  struct RowPlan {
    int row;              // k * n + j
    bool has_wall_links;
    std::array<Pull, D3Q19::kQ> pulls;
    // The cell centre's distance from the wall and the unit vector from the
    // axis to it (y, z), for the wall function.
    double wall_distance;
    std::array<double, 2> radial;
    std::array<double, D3Q19::kQ> wall_term;
    // AA: the row's slot in Populations::second_sources for each population
    // with a second source (b != 0), else -1; and in wall_self (-1: none).
    std::array<int, D3Q19::kQ> second_source;
    int wall_self;
  };
  // This rank's populations in one storage type: the pull kernel's two
  // lattices (AA: `next` stays empty) and the planes below the slab (x = -1)
  // and above it (x = nx()), index dir * n^2 + row, of which only the
  // directions that stream across are filled. The ghost planes hold the
  // neighbour rank's stored values, so that a seam cell reads the same bits on
  // any number of ranks.
  // AA only, gathered before each pass (nx() values per slot): the second
  // Bouzidi sources, which another cell overwrites during the pass, and the
  // wall-function rows' own last populations (19 slots a row).
  template <class Real>
  struct Populations {
    BasicPipeLattice<Real> current, next;
    std::vector<Real> ghost_below, ghost_above;
    std::vector<Real> second_sources, wall_self;
  };
  // Post-collision population `dir` of the cells (row, x + shift) of a row,
  // as the pull layout holds it.
  struct Slot {
    int dir, row, shift;
  };
  // Where the current layout holds it: itself in the pull layout; in the
  // streamed layout, the slot the neighbour pass wrote it into (the first
  // pull source of opp(dir) of the cell's row).
  Slot located(Slot s) const;
  // The cross-section row population `dir` of row `row` streams into, -1 if solid.
  int streamed_row(int dir, int row) const;
  // A second source of the AA kernel: fluid_rows_[plan]'s population `dir`.
  struct SecondSource {
    int plan, dir;
  };
  // AA: gathers every second source and wall-self row from the current layout.
  template <class Real>
  void gather_pass_inputs(Populations<Real>& pop);
  // Copies the nx() stored values of `s` in the current layout to `out`.
  template <class Real>
  void gather_row(const Populations<Real>& pop, Slot s, Real* out) const;
  // AA, after a neighbour pass: sends what the seam cells wrote into the
  // ghost planes back to the planes they belong to (collective).
  template <class Real>
  void return_ghost_writes_on(Populations<Real>& pop);
  template <class Real>
  void return_end_wall_reflections(Populations<Real>& pop);
  void plan_rows();
  template <class Real>
  PipeStepTotals step_on(Populations<Real>& pop);
  template <class Real>
  void exchange_halo_on(Populations<Real>& pop);
  // closed_ends: the ghost planes beyond x = 0 and x = nx as half-way bounce-back.
  template <class Real>
  void reflect_at_end_walls(Populations<Real>& pop);
  // Post-collision population `dir` of lattice row `row` at local column x,
  // -1 and nx() being the ghost planes, widened, from the current layout.
  template <class Real>
  double source(const Populations<Real>& pop, int dir, int row, int x) const;
  // The stored value at a slot of the lattice or a ghost plane (Pop: a
  // Populations, const or not).
  template <class Pop>
  static auto& stored_at(Pop& pop, int n, int dir, int row, int x);
  template <class Real>
  void pull_cell(const Populations<Real>& pop, const RowPlan& plan, int x,
                 double (&f)[D3Q19::kQ]) const;

  PipeLatticeParameters lattice_;
  CollisionParameters collision_;
  PipeCrossSection section_;
  std::vector<std::uint8_t> fluid_;  // per cross-section cell
  std::vector<WallLink> links_;
  std::vector<RowPlan> fluid_rows_;
  std::vector<int> plan_of_row_;  // per cross-section row: its index in fluid_rows_, -1 if solid
  std::array<double, 3> accel_{};
  SlabCommunicator& comm_;
  AxisSlab slab_;
  std::variant<Populations<double>, Populations<float>> populations_;
  bool streamed_in_place_ = false;
  std::vector<SecondSource> second_sources_;
  std::vector<int> wall_self_plans_;  // AA with a wall function: the wall rows' plans
  std::vector<double> halo_send_below_, halo_send_above_, halo_from_below_, halo_from_above_;
  // fluid_rows_[layer_begin_[l] .. layer_begin_[l + 1]) share one k: the unit of
  // the OpenMP loop, each with its own per-plane sums (kSumsPerPlane x nx()).
  std::vector<std::size_t> layer_begin_;
  std::vector<double> layer_sums_;
  std::vector<RowRelaxation> row_relaxation_;  // per fluid row
  // Radial bins: each fluid row's bin, per-layer sums (mass, then momentum,
  // over nx planes per bin) and the last step's totals.
  int bins_ = 0;
  std::vector<int> row_bin_;
  std::vector<double> layer_bin_sums_;
  std::vector<double> bin_mass_, bin_momentum_x_;
  const PipeWallFunction* wall_function_ = nullptr;
  double wall_share_ = 0;  // 2 pi R over the cross-section's cells with wall links
};

}  // namespace pf::lbm
