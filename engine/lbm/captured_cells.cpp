// Run-length layout of the captured cells (see captured_cells.hpp).
#include "engine/lbm/captured_cells.hpp"

#include <stdexcept>

namespace pf::lbm {

void CapturedCells::assign(int nx, int ny, std::span<const std::uint32_t> cells) {
  cells_.assign(cells.begin(), cells.end());
  runs_.clear();
  row_first_run_.assign(static_cast<std::size_t>(ny) + 1, 0);
  int row = 0;
  for (std::size_t k = 0; k < cells_.size(); ++k) {
    if (k > 0 && cells_[k] <= cells_[k - 1])
      throw std::invalid_argument("CapturedCells: cells must be strictly increasing");
    const int y = static_cast<int>(cells_[k] / nx), x = static_cast<int>(cells_[k] % nx);
    if (y >= ny) throw std::invalid_argument("CapturedCells: cell outside the lattice");
    for (; row < y; ++row) row_first_run_[row + 1] = runs_.size();
    const bool extends = !runs_.empty() && row_first_run_[y] < runs_.size() && runs_.back().x_end == x;
    if (extends) {
      ++runs_.back().x_end;
    } else {
      runs_.push_back({x, x + 1, k});
    }
  }
  for (; row < ny; ++row) row_first_run_[row + 1] = runs_.size();
  streamed_.resize(kQ * cells_.size());
  collided_at_.resize(kQ * cells_.size());
  rho_.resize(cells_.size());
  ux_.resize(cells_.size());
  uy_.resize(cells_.size());
  tau_.resize(cells_.size());
}

}  // namespace pf::lbm
