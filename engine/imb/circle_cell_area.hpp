// Exact area of a circle inside an axis-aligned rectangle (the IMB solid fraction,
// docs/method.md section 5).
#pragma once

#include <algorithm>
#include <cmath>

namespace pf::imb {

// Area of the disk of radius r centred at (cx, cy) inside [x0, x1] x [y0, y1].
// Exact (closed form by inclusion-exclusion of quadrant areas), so a disk's
// cell fractions sum to pi r^2 up to round-off.
double circle_rectangle_area(double cx, double cy, double r, double x0, double y0, double x1,
                             double y1);

// The same areas over a grid of cells: the quadrant areas are built from
// antiderivatives of the half-chord that depend on one grid line each, so a
// disk's ring of cut cells costs one arcsine per grid line instead of up to
// 24 per cell. Bit-identical to circle_rectangle_area. Coordinates are
// relative to the centre.
class CircleQuadrants {
 public:
  struct VerticalLine {
    double x_clamped;  // x clamped to [-r, r]
    double integral;   // antiderivative at x_clamped
  };
  struct HorizontalLine {
    double y;
    double half_width;  // sqrt(r^2 - y^2) where |y| < r
    double integral_plus, integral_minus;  // antiderivative at +-half_width
  };

  explicit CircleQuadrants(double r);
  VerticalLine vertical(double x) const;
  HorizontalLine horizontal(double y) const;
  // Area of the disk inside X <= x, Y <= y.
  double quadrant(const VerticalLine& x, const HorizontalLine& y) const;
  // Area inside [x0, x1] x [y0, y1], clamped to [0, cell_area].
  double rectangle(const VerticalLine& x0, const VerticalLine& x1, const HorizontalLine& y0,
                   const HorizontalLine& y1, double cell_area) const;
  // The same from the quadrant areas at its corners (q10 = quadrant(x1, y0)),
  // for a grid of cells that share them.
  static double rectangle(double q00, double q10, double q01, double q11, double cell_area);

 private:
  double r_;
  double integral_at_minus_r_;
};

// Inline: a bed evaluates tens of corners a ring and hundreds of rings a step.
namespace circle_detail {

// Integral of the chord 2h over [a, b] from the antiderivative at both ends.
inline double chord(double a, double b, double integral_a, double integral_b) {
  return b > a ? 2.0 * (integral_b - integral_a) : 0.0;
}

}  // namespace circle_detail

// Integral over X (within [-r, r], X <= x) of the chord height inside Y <= y:
// 2h where h <= y (the whole chord is below), y + h where |y| < h, 0 where h <= -y.
inline double CircleQuadrants::quadrant(const VerticalLine& x, const HorizontalLine& y) const {
  const double xc = x.x_clamped;
  if (y.y <= -r_ || xc <= -r_) return 0.0;
  if (y.y >= r_) return circle_detail::chord(-r_, xc, integral_at_minus_r_, x.integral);
  const double a = y.half_width;  // where h(X) = |y|
  const double lo = -a;
  const bool x_inside = xc < a;
  const double hi = x_inside ? xc : a;
  // Middle band |X| <= a: integrand y + h.
  double area = 0.0;
  if (hi > lo)
    area += y.y * (hi - lo) + 0.5 * circle_detail::chord(lo, hi, y.integral_minus,
                                                         x_inside ? x.integral : y.integral_plus);
  if (y.y > 0) {
    // Outer bands |X| > a, where the whole chord lies below y.
    const bool x_left = xc < -a;
    area += circle_detail::chord(-r_, x_left ? xc : -a, integral_at_minus_r_,
                                 x_left ? x.integral : y.integral_minus);
    if (xc > a) area += circle_detail::chord(a, xc, y.integral_plus, x.integral);
  }
  return area;
}

inline double CircleQuadrants::rectangle(const VerticalLine& x0, const VerticalLine& x1,
                                         const HorizontalLine& y0, const HorizontalLine& y1,
                                         double cell_area) const {
  return rectangle(quadrant(x0, y0), quadrant(x1, y0), quadrant(x0, y1), quadrant(x1, y1),
                   cell_area);
}

inline double CircleQuadrants::rectangle(double q00, double q10, double q01, double q11,
                                         double cell_area) {
  const double area = q11 - q01 - q10 + q00;
  return std::clamp(area, 0.0, cell_area);
}

}  // namespace pf::imb
