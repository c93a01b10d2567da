// LbmField: the D2Q9 populations of an nx-by-ny lattice in structure-of-arrays layout.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <vector>

#include "engine/lbm/d2q9.hpp"
#include "engine/lbm/population_storage.hpp"

namespace pf::lbm {

// Population i of cell (x, y) lives at f[i * cells + y * nx + x]: each
// direction is one contiguous array, so the kernel streams 9 unit-stride arrays.
// Real is double (the populations) or float (the populations minus their weights).
template <class Real>
class BasicLbmField {
 public:
  BasicLbmField() = default;
  BasicLbmField(int nx, int ny)
      : nx_(nx), ny_(ny), cells_(static_cast<std::size_t>(nx) * ny), data_(kQ * cells_, Real(0)) {
    if (nx < 3 || ny < 2) throw std::invalid_argument("LbmField: lattice must be at least 3 x 2 cells");
  }

  int nx() const { return nx_; }
  int ny() const { return ny_; }
  std::size_t cells() const { return cells_; }
  std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * nx_ + x; }

  Real* direction(int i) { return data_.data() + i * cells_; }
  const Real* direction(int i) const { return data_.data() + i * cells_; }
  Real& at(int i, int x, int y) { return data_[i * cells_ + index(x, y)]; }
  Real at(int i, int x, int y) const { return data_[i * cells_ + index(x, y)]; }

  std::vector<Real>& raw() { return data_; }
  const std::vector<Real>& raw() const { return data_; }

 private:
  int nx_ = 0;
  int ny_ = 0;
  std::size_t cells_ = 0;
  std::vector<Real> data_;
};

using LbmField = BasicLbmField<double>;
using LbmField32 = BasicLbmField<float>;

}  // namespace pf::lbm
