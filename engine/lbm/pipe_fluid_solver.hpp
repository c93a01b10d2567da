// PipeFluidSolver: the D3Q19 fluid of the 3D pipe (docs/method.md section 9):
// periodic along the axis x, inside a round wall with interpolated bounce-back
// (or a periodic box, for verification), advanced by a fused pull
// stream-collide kernel with the lattice-generic operators of
// lattice_collision.hpp (OpenMP over the cross-section's layers of rows along x).
// The lattice may be one slab of x-planes of a pipe split over ranks
// (engine/core/axis_slabs.hpp): the populations that stream across a cut
// arrive in ghost planes, and every total is summed plane by plane in global
// plane order, so that a run gives the same bits on any number of ranks and
// threads.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "engine/core/axis_slabs.hpp"
#include "engine/lbm/collision.hpp"
#include "engine/lbm/d3q19.hpp"
#include "engine/lbm/pipe_wall_model.hpp"
#include "engine/lbm/round_pipe_wall.hpp"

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
};

// The population i of cell (x, j, k) lives at f[i * stride + (k * n + j) * nx + x]:
// one contiguous array per direction, rows of nx cells along the axis. The
// stride is the cell count padded to an odd number of cache lines: with a
// power-of-two lattice (64^3, 256^3) the 19 arrays would otherwise start on
// the same cache sets, and the kernel's 38 streams would evict each other
// (a 64^3 copy ran 3.5x slower than a 62^3 one, bench/README.md).
class PipeLattice {
 public:
  PipeLattice() = default;
  PipeLattice(int nx, int n)
      : nx_(nx), n_(n), cells_(std::size_t(nx) * n * n), stride_(padded_stride(cells_)),
        data_(D3Q19::kQ * stride_) {}
  int nx() const { return nx_; }
  int n() const { return n_; }
  std::size_t cells() const { return cells_; }
  std::size_t stride() const { return stride_; }
  std::size_t index(int x, int j, int k) const { return (std::size_t(k) * n_ + j) * nx_ + x; }
  double* direction(int i) { return data_.data() + i * stride_; }
  const double* direction(int i) const { return data_.data() + i * stride_; }
  // Every population direction by direction without the padding (19 x cells values).
  std::vector<double> unpadded() const {
    std::vector<double> out;
    out.reserve(D3Q19::kQ * cells_);
    for (int i = 0; i < D3Q19::kQ; ++i) out.insert(out.end(), direction(i), direction(i) + cells_);
    return out;
  }
  // The storage, padding included (it stays zero): for swapping and comparing whole lattices.
  std::vector<double>& raw() { return data_; }
  const std::vector<double>& raw() const { return data_; }

  static std::size_t padded_stride(std::size_t cells) {
    constexpr std::size_t kLine = 64 / sizeof(double);
    std::size_t lines = (cells + kLine - 1) / kLine;
    if (lines % 2 == 0) ++lines;
    return lines * kLine;
  }

 private:
  int nx_ = 0, n_ = 0;
  std::size_t cells_ = 0, stride_ = 0;
  std::vector<double> data_;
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

  int nx() const { return current_.nx(); }  // this rank's planes
  int n() const { return current_.n(); }  // cells along y and z
  const AxisSlab& slab() const { return slab_; }
  SlabCommunicator& communicator() const { return comm_; }
  std::size_t cells() const { return current_.cells(); }  // this rank's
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
  // exchanges the ghost planes (collective over the ranks).
  PipeStepTotals step();

  // Fills the ghost planes from the neighbouring ranks' current populations;
  // call it (on every rank) after writing current() directly.
  void exchange_halo();

  // The state the next collision sees: streamed moments with Guo's half-force shift.
  void compute_macroscopic(PipeMacroscopic& out) const;

  // The populations the next collision of fluid cell `cell` (this rank's
  // index, as PipeLattice::index) starts from: the pull of step() with its
  // wall weights and mass correction, read from current() and the ghost
  // planes. The 3D IMB (engine/imb/sphere_coupling.hpp) takes them before
  // step() for the cells its spheres cover.
  void streamed_populations(std::size_t cell, double (&f)[D3Q19::kQ]) const;

  const PipeLattice& current() const { return current_; }
  PipeLattice& current() { return current_; }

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
  };
  void plan_rows();
  // closed_ends: the ghost planes beyond x = 0 and x = nx as half-way bounce-back.
  void reflect_at_end_walls();
  // Population `dir` of lattice row `row` at local column x, -1 and nx() being the ghost planes.
  double source(int dir, int row, int x) const;
  void pull_cell(const RowPlan& plan, int x, double (&f)[D3Q19::kQ]) const;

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
  PipeLattice current_, next_;
  // The plane below the slab (x = -1) and the one above (x = nx()), index
  // dir * n^2 + row; only the directions that stream across are filled.
  std::vector<double> ghost_below_, ghost_above_;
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
