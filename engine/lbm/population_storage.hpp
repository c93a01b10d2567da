// How a lattice stores its populations (docs/method.md section 3, "Storage
// precision"), shared by the D2Q9 channel and the D3Q19 pipe: the arithmetic is
// float64 either way, only the stored value changes.
#pragma once

#include "engine/lbm/d2q9.hpp"

namespace pf::lbm {

// kFloat32 stores f_i - w_i (FluidX3D's shift): the deviation from rest, which
// float32 resolves to ~1e-7 of itself instead of ~1e-7 of f_i.
enum class PopulationPrecision { kFloat64, kFloat32 };

// The scene's spelling (fluid.precision).
inline const char* precision_name(PopulationPrecision p) {
  return p == PopulationPrecision::kFloat32 ? "float32" : "float64";
}

// Population i of a `Lattice` (a descriptor with kWeight, d2q9.hpp, d3q19.hpp)
// as the arithmetic sees it, from its stored value, and back. float storage
// holds f_i - w_i; double storage f_i itself (nothing added, so float64 runs
// stay bit for bit what they were).
template <class Real, class Lattice = D2Q9>
inline double load_population(Real stored, int i) {
  if constexpr (sizeof(Real) == sizeof(double)) {
    (void)i;
    return stored;
  } else {
    return static_cast<double>(stored) + Lattice::kWeight[i];
  }
}
template <class Real, class Lattice = D2Q9>
inline Real store_population(double f, int i) {
  if constexpr (sizeof(Real) == sizeof(double)) {
    (void)i;
    return f;
  } else {
    return static_cast<Real>(f - Lattice::kWeight[i]);
  }
}

}  // namespace pf::lbm
