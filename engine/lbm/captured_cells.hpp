// CapturedCells: a short list of cells whose streamed populations, moments
// and relaxation time the fused kernel hands out while it collides them, so
// that a coupling (the IMB's covered cells) needs no second gather and no
// second evaluation of the moments or of the LES tau*.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "engine/lbm/d2q9.hpp"

namespace pf::lbm {

class CapturedCells {
 public:
  // Consecutive cells of one row: slots first_slot .. first_slot + (x_end - x_begin).
  struct Run {
    int x_begin;
    int x_end;  // one past the last
    std::size_t first_slot;
  };

  // Cells as y * nx + x, strictly increasing: slot k is cells[k].
  void assign(int nx, int ny, std::span<const std::uint32_t> cells);

  std::size_t size() const { return cells_.size(); }
  std::span<const std::uint32_t> cells() const { return cells_; }
  // Every row's runs, row by row.
  std::span<const Run> runs() const { return runs_; }
  std::span<const Run> row_runs(int y) const {
    return {runs_.data() + row_first_run_[y], runs_.data() + row_first_run_[y + 1]};
  }

  // Filled by FluidSolver::stream_collide() for every slot: the populations
  // the collision started from, rho and u (with the Guo half-force shift) and tau.
  double* streamed(int i) { return streamed_.data() + i * cells_.size(); }
  const double* streamed(int i) const { return streamed_.data() + i * cells_.size(); }
  // Where the collision left population i of each slot: an offset from
  // FluidSolver::collided_populations(). The streaming scheme decides it (the
  // AA pattern's neighbour pass leaves it in a neighbour's slot).
  std::int64_t* collided_at(int i) { return collided_at_.data() + i * cells_.size(); }
  const std::int64_t* collided_at(int i) const { return collided_at_.data() + i * cells_.size(); }
  double* rho() { return rho_.data(); }
  double* ux() { return ux_.data(); }
  double* uy() { return uy_.data(); }
  double* tau() { return tau_.data(); }
  const double* rho() const { return rho_.data(); }
  const double* ux() const { return ux_.data(); }
  const double* uy() const { return uy_.data(); }
  const double* tau() const { return tau_.data(); }

 private:
  std::vector<std::uint32_t> cells_;
  std::vector<Run> runs_;
  std::vector<std::size_t> row_first_run_;  // ny + 1 offsets into runs_
  std::vector<double> streamed_;            // kQ x size(), direction-major
  std::vector<std::int64_t> collided_at_;   // kQ x size(), direction-major
  std::vector<double> rho_, ux_, uy_, tau_;
};

}  // namespace pf::lbm
