// Run-length layout of the covered cells (see covered_cells.hpp).
#include "engine/lbm/covered_cells.hpp"

#include <stdexcept>

namespace pf::lbm {

void CoveredCells::assign(int nx, int ny, std::span<const std::uint32_t> cells) {
  cells_.assign(cells.begin(), cells.end());
  runs_.clear();
  row_first_run_.assign(static_cast<std::size_t>(ny) + 1, 0);
  int row = 0;
  for (std::size_t k = 0; k < cells_.size(); ++k) {
    if (k > 0 && cells_[k] <= cells_[k - 1])
      throw std::invalid_argument("CoveredCells: cells must be strictly increasing");
    const int y = static_cast<int>(cells_[k] / nx), x = static_cast<int>(cells_[k] % nx);
    if (y >= ny) throw std::invalid_argument("CoveredCells: cell outside the lattice");
    for (; row < y; ++row) row_first_run_[row + 1] = runs_.size();
    const bool extends = !runs_.empty() && row_first_run_[y] < runs_.size() && runs_.back().x_end == x;
    if (extends) {
      ++runs_.back().x_end;
    } else {
      runs_.push_back({x, x + 1, k});
    }
  }
  for (; row < ny; ++row) row_first_run_[row + 1] = runs_.size();
  for (std::vector<double>* v : {&solid_fraction_, &solid_velocity_x_, &solid_velocity_y_, &gained_x_, &gained_y_})
    v->assign(cells_.size(), 0.0);
}

}  // namespace pf::lbm
