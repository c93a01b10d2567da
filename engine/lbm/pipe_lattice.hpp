// BasicPipeLattice: the D3Q19 populations of one slab of the 3D pipe in
// structure-of-arrays layout, stored as float64 populations or as float32
// deviations f_i - w_i (population_storage.hpp).
#pragma once

#include <cstddef>
#include <vector>

#include "engine/lbm/d3q19.hpp"
#include "engine/lbm/population_storage.hpp"

namespace pf::lbm {

// The population i of cell (x, j, k) lives at f[i * stride + (k * n + j) * nx + x]:
// one contiguous array per direction, rows of nx cells along the axis. The
// stride is the cell count padded to an odd number of cache lines: with a
// power-of-two lattice (64^3, 256^3) the 19 arrays would otherwise start on
// the same cache sets, and the kernel's 38 streams would evict each other
// (a 64^3 copy ran 3.5x slower than a 62^3 one, bench/README.md).
template <class Real>
class BasicPipeLattice {
 public:
  BasicPipeLattice() = default;
  BasicPipeLattice(int nx, int n)
      : nx_(nx), n_(n), cells_(std::size_t(nx) * n * n), stride_(padded_stride(cells_)),
        data_(D3Q19::kQ * stride_) {}
  int nx() const { return nx_; }
  int n() const { return n_; }
  std::size_t cells() const { return cells_; }
  std::size_t stride() const { return stride_; }
  std::size_t index(int x, int j, int k) const { return (std::size_t(k) * n_ + j) * nx_ + x; }
  Real* direction(int i) { return data_.data() + i * stride_; }
  const Real* direction(int i) const { return data_.data() + i * stride_; }
  // Every stored value direction by direction without the padding (19 x
  // cells values; float values widened exactly to double).
  std::vector<double> unpadded() const {
    std::vector<double> out;
    out.reserve(D3Q19::kQ * cells_);
    for (int i = 0; i < D3Q19::kQ; ++i) out.insert(out.end(), direction(i), direction(i) + cells_);
    return out;
  }
  // The storage, padding included (it stays zero): for swapping and comparing whole lattices.
  std::vector<Real>& raw() { return data_; }
  const std::vector<Real>& raw() const { return data_; }

  static std::size_t padded_stride(std::size_t cells) {
    constexpr std::size_t kLine = 64 / sizeof(Real);
    std::size_t lines = (cells + kLine - 1) / kLine;
    if (lines % 2 == 0) ++lines;
    return lines * kLine;
  }

 private:
  int nx_ = 0, n_ = 0;
  std::size_t cells_ = 0, stride_ = 0;
  std::vector<Real> data_;
};

using PipeLattice = BasicPipeLattice<double>;
using PipeLattice32 = BasicPipeLattice<float>;

}  // namespace pf::lbm
