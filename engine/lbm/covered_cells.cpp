// Run-length layout of the covered cells (see covered_cells.hpp).
#include "engine/lbm/covered_cells.hpp"

#include <stdexcept>

namespace pf::lbm {

void CoveredCells::assign(int nx, int ny, std::span<const std::uint32_t> cells, Inputs inputs) {
  cells_.assign(cells.begin(), cells.end());
  runs_.clear();
  row_first_run_.assign(static_cast<std::size_t>(ny) + 1, 0);
  // Row by row without a division per cell: a dense bed re-lays its covered cells every step.
  int row = 0;
  std::uint32_t row_begin = 0;
  const std::uint32_t row_width = static_cast<std::uint32_t>(nx);
  const std::uint32_t lattice_end = row_width * static_cast<std::uint32_t>(ny);
  // The row's last run ends at run_end (-1: none yet), kept in a register rather than read back
  // from runs_ and row_first_run_ each cell.
  int run_end = -1;
  for (std::size_t k = 0; k < cells_.size(); ++k) {
    const std::uint32_t cell = cells_[k];
    if (k > 0 && cell <= cells_[k - 1])
      throw std::invalid_argument("CoveredCells: cells must be strictly increasing");
    if (cell >= lattice_end) throw std::invalid_argument("CoveredCells: cell outside the lattice");
    for (; cell >= row_begin + row_width; row_begin += row_width) {
      row_first_run_[++row] = runs_.size();
      run_end = -1;
    }
    const int x = static_cast<int>(cell - row_begin);
    if (x == run_end) {
      ++runs_.back().x_end;
    } else {
      runs_.push_back({x, x + 1, k});
    }
    run_end = x + 1;
  }
  for (; row < ny; ++row) row_first_run_[row + 1] = runs_.size();
  // A bed's coupling re-lays its cells every step and then writes every input, and the next
  // stream_collide() every output: zeroing them first was a tenth of its map (2026-12-18).
  for (std::vector<double>* v : {&solid_fraction_, &solid_velocity_x_, &solid_velocity_y_, &gained_x_, &gained_y_}) {
    if (inputs == Inputs::kZeroed)
      v->assign(cells_.size(), 0.0);
    else
      v->resize(cells_.size());
  }
}

}  // namespace pf::lbm
