// CoveredCells: the cells a solid covers in part or whole, which the fluid
// kernel collides as partially saturated cells (Noble & Torczynski 1998,
// docs/method.md section 5) in the same pass as every other cell: it blends
// the solid term into the populations it has in registers, and hands back the
// momentum that term gave the fluid. The coupling that owns the solids
// (imb::ImbCoupling) fills each cell's solid fraction and solid velocity
// before the step and turns the momentum into loads after it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace pf::lbm {

// The weight B of the solid term in a cell of solid fraction eps.
enum class SolidWeighting {
  kNobleTorczynski,  // B = eps (tau - 1/2) / ((1 - eps) + (tau - 1/2)), the study's
  kSolidFraction,    // B = eps, used by several later codes
};

// B for a cell the fluid relaxes with tau (the LES's tau* where it is on).
inline double solid_weight(SolidWeighting weighting, double solid_fraction, double tau) {
  if (weighting == SolidWeighting::kSolidFraction) return solid_fraction;
  const double t = tau - 0.5;
  return solid_fraction * t / ((1.0 - solid_fraction) + t);
}

class CoveredCells {
 public:
  // Consecutive cells of one row: slots first_slot .. first_slot + (x_end - x_begin).
  struct Run {
    int x_begin;
    int x_end;  // one past the last
    std::size_t first_slot;
  };

  // What assign() leaves in the slots (inputs: solid fraction and velocity; outputs: the
  // momentum gained).
  enum class Inputs {
    kZeroed,          // plain fluid at rest, nothing gained: every value 0
    kWrittenByCaller  // unspecified: the caller writes every input before the next step, whose
                      // stream_collide() writes every output
  };
  // Cells as y * nx + x, strictly increasing: slot k is cells[k].
  void assign(int nx, int ny, std::span<const std::uint32_t> cells,
              Inputs inputs = Inputs::kZeroed);

  std::size_t size() const { return cells_.size(); }
  std::span<const std::uint32_t> cells() const { return cells_; }
  // Every row's runs, row by row.
  std::span<const Run> runs() const { return runs_; }
  std::span<const Run> row_runs(int y) const {
    return {runs_.data() + row_first_run_[y], runs_.data() + row_first_run_[y + 1]};
  }
  // The covered cells of rows 0 .. y - 1 (y in [0, ny]).
  std::size_t cells_below_row(int y) const {
    const std::size_t run = row_first_run_[y];
    return run < runs_.size() ? runs_[run].first_slot : cells_.size();
  }

  // Inputs, per slot: the solid fraction eps in [0, 1] and the solid's
  // velocity u_s there (lattice units). A cell of eps = 0 collides exactly
  // as plain fluid.
  SolidWeighting weighting() const { return weighting_; }
  void set_weighting(SolidWeighting weighting) { weighting_ = weighting; }
  double* solid_fraction() { return solid_fraction_.data(); }
  double* solid_velocity_x() { return solid_velocity_x_.data(); }
  double* solid_velocity_y() { return solid_velocity_y_.data(); }
  const double* solid_fraction() const { return solid_fraction_.data(); }
  const double* solid_velocity_x() const { return solid_velocity_x_.data(); }
  const double* solid_velocity_y() const { return solid_velocity_y_.data(); }

  // Outputs of FluidSolver::stream_collide(), per slot: the momentum the
  // solid term gave the fluid in that step, B sum_i Omega_s_i c_i.
  double* gained_x() { return gained_x_.data(); }
  double* gained_y() { return gained_y_.data(); }
  const double* gained_x() const { return gained_x_.data(); }
  const double* gained_y() const { return gained_y_.data(); }

 private:
  std::vector<std::uint32_t> cells_;
  std::vector<Run> runs_;
  std::vector<std::size_t> row_first_run_;  // ny + 1 offsets into runs_
  SolidWeighting weighting_ = SolidWeighting::kNobleTorczynski;
  std::vector<double> solid_fraction_, solid_velocity_x_, solid_velocity_y_;
  std::vector<double> gained_x_, gained_y_;
};

}  // namespace pf::lbm
