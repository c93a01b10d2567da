// The DEM domain: a channel between straight walls at y = 0 and y = height, periodic in x or
// closed by end walls at x = 0 and x = length (pipe.ends: walls).
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace pf::dem {

struct Domain {
  double length_m = 0.5;   // L: period in x (docs/method.md section 1)
  double height_m = 0.1;   // D: pipe diameter, walls at y = 0 and y = D
  bool periodic_x = true;  // false: a closed box, with contact walls at x = 0 and x = L
};

// x wrapped into [0, L). The guard handles x = -tiny, whose floor wrap rounds to exactly L.
inline double wrap_x(double x_m, double length_m) {
  double wrapped = x_m - length_m * std::floor(x_m / length_m);
  if (wrapped >= length_m) wrapped -= length_m;
  return wrapped < 0.0 ? 0.0 : wrapped;
}

// Minimum-image separation along a periodic axis of period L. Wrapped positions give
// |dx| < L, where round(q) is one of -1, 0, 1 (the sign of 0 kept): found by comparison, as
// std::round is a library call here and this runs for every listed pair every substep.
inline double minimum_image(double dx_m, double length_m) {
  const double periods = dx_m / length_m;
  if (!(std::abs(periods) < 1.5)) return dx_m - length_m * std::round(periods);
  const double nearest =
      periods >= 0.5 ? 1.0 : (periods <= -0.5 ? -1.0 : std::copysign(0.0, periods));
  return dx_m - length_m * nearest;
}

// to - from, with the minimum image along x (axis 0) when periodic, in 2D or 3D. Assembled
// from scalars: writing the wrapped x into a vector in memory stalls the load of the whole
// vector that follows (store forwarding), in loops that run over every listed pair.
template <int Dim>
Eigen::Matrix<double, Dim, 1> separation(const Eigen::Matrix<double, Dim, 1>& from,
                                         const Eigen::Matrix<double, Dim, 1>& to, bool periodic_x,
                                         double length_m) {
  double dx_m = to.x() - from.x();
  if (periodic_x) dx_m = minimum_image(dx_m, length_m);
  if constexpr (Dim == 2) {
    return {dx_m, to.y() - from.y()};
  } else {
    return {dx_m, to.y() - from.y(), to.z() - from.z()};
  }
}

}  // namespace pf::dem
