// PipeFluidSolver: the D3Q19 fluid of the 3D pipe (docs/method.md section 9):
// periodic along the axis x, inside a round wall with interpolated bounce-back
// (or a periodic box, for verification), advanced by a fused pull
// stream-collide kernel with the lattice-generic operators of
// lattice_collision.hpp (OpenMP over lattice rows along x).
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "engine/lbm/collision.hpp"
#include "engine/lbm/d3q19.hpp"
#include "engine/lbm/round_pipe_wall.hpp"

namespace pf::lbm {

// What bounds the cross-section: the round pipe wall or nothing (periodic in
// y and z, for the Taylor-Green box).
enum class CrossSectionBoundary { kRoundPipe, kPeriodic };

// How a link that crosses the round wall returns its population:
// kInterpolated is Bouzidi et al.'s linear rule; kStaircase the half-way
// bounce-back on the voxelised circle (the first-order wall, for comparison).
enum class WallRule { kInterpolated, kStaircase };

struct PipeLatticeParameters {
  int nx = 4;  // cells along the axis
  CrossSectionBoundary boundary = CrossSectionBoundary::kRoundPipe;
  double diameter = 16;  // kRoundPipe: the circle's diameter, lattice units
  int box_cells = 16;    // kPeriodic: cells along y and z
  WallRule wall = WallRule::kInterpolated;
  // Interpolated bounce-back gains or loses a little mass at every wall link;
  // with this on the difference against half-way bounce-back is taken from the
  // cell's rest population, so the lattice keeps its mass to round-off
  // (docs/method.md section 9).
  bool conserve_mass = true;
};

// The population i of cell (x, j, k) lives at f[i * cells + (k * n + j) * nx + x]:
// one contiguous array per direction, rows of nx cells along the axis.
class PipeLattice {
 public:
  PipeLattice() = default;
  PipeLattice(int nx, int n) : nx_(nx), n_(n), cells_(std::size_t(nx) * n * n), data_(D3Q19::kQ * cells_) {}
  int nx() const { return nx_; }
  int n() const { return n_; }
  std::size_t cells() const { return cells_; }
  std::size_t index(int x, int j, int k) const { return (std::size_t(k) * n_ + j) * nx_ + x; }
  double* direction(int i) { return data_.data() + i * cells_; }
  const double* direction(int i) const { return data_.data() + i * cells_; }
  std::vector<double>& raw() { return data_; }
  const std::vector<double>& raw() const { return data_; }

 private:
  int nx_ = 0, n_ = 0;
  std::size_t cells_ = 0;
  std::vector<double> data_;
};

// Sums over the fluid cells of one stream_collide(), reduced in a fixed order.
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
  PipeFluidSolver(const PipeLatticeParameters& lattice, const CollisionParameters& collision);

  int nx() const { return current_.nx(); }
  int n() const { return current_.n(); }  // cells along y and z
  std::size_t cells() const { return current_.cells(); }
  std::size_t fluid_cells() const { return fluid_rows_.size() * std::size_t(nx()); }
  const PipeLatticeParameters& lattice() const { return lattice_; }
  const CollisionParameters& collision() const { return collision_; }
  const PipeCrossSection& cross_section() const { return section_; }
  bool is_fluid(int j, int k) const { return fluid_[std::size_t(k) * n() + j] != 0; }
  std::span<const WallLink> wall_links() const { return links_; }

  void set_body_acceleration(const std::array<double, 3>& g) { accel_ = g; }
  const std::array<double, 3>& body_acceleration() const { return accel_; }

  // f = f_eq(rho, u) in every cell; the spans are indexed as PipeLattice::index.
  void initialize_equilibrium(std::span<const double> rho, std::span<const double> ux,
                              std::span<const double> uy, std::span<const double> uz);

  // Streams and collides the current field into the next one, then swaps.
  PipeStepTotals step();

  // The state the next collision sees: streamed moments with Guo's half-force shift.
  void compute_macroscopic(PipeMacroscopic& out) const;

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
  };
  void plan_rows();

  PipeLatticeParameters lattice_;
  CollisionParameters collision_;
  PipeCrossSection section_;
  std::vector<std::uint8_t> fluid_;  // per cross-section cell
  std::vector<WallLink> links_;
  std::vector<RowPlan> fluid_rows_;
  std::array<double, 3> accel_{};
  PipeLattice current_, next_;
  std::vector<PipeStepTotals> row_totals_;
};

}  // namespace pf::lbm
