// Exact circle-rectangle intersection area (see circle_cell_area.hpp).
#include "engine/imb/circle_cell_area.hpp"

#include <algorithm>
#include <cmath>

namespace pf::imb {

namespace {

// Antiderivative of the half-chord h(X) = sqrt(r^2 - X^2) on [-r, r].
double half_chord_integral(double x, double r) {
  const double s = std::sqrt(std::max(0.0, r * r - x * x));
  return 0.5 * (x * s + r * r * std::asin(std::clamp(x / r, -1.0, 1.0)));
}

// Integral of the chord 2h over [a, b] from the antiderivative at both ends.
double chord(double a, double b, double integral_a, double integral_b) {
  return b > a ? 2.0 * (integral_b - integral_a) : 0.0;
}

}  // namespace

CircleQuadrants::CircleQuadrants(double r) : r_(r), integral_at_minus_r_(half_chord_integral(-r, r)) {}

CircleQuadrants::VerticalLine CircleQuadrants::vertical(double x) const {
  const double xc = std::clamp(x, -r_, r_);
  return {xc, half_chord_integral(xc, r_)};
}

CircleQuadrants::HorizontalLine CircleQuadrants::horizontal(double y) const {
  if (y <= -r_ || y >= r_) return {y, 0.0, 0.0, 0.0};
  const double a = std::sqrt(r_ * r_ - y * y);
  // The antiderivative is odd to the bit (asin is, and every other step is a
  // product or sum whose sign flips exactly): one arcsine for both ends.
  const double integral_plus = half_chord_integral(a, r_);
  return {y, a, integral_plus, -integral_plus};
}

// Integral over X (within [-r, r], X <= x) of the chord height inside Y <= y:
// 2h where h <= y (the whole chord is below), y + h where |y| < h, 0 where h <= -y.
double CircleQuadrants::quadrant(const VerticalLine& x, const HorizontalLine& y) const {
  const double xc = x.x_clamped;
  if (y.y <= -r_ || xc <= -r_) return 0.0;
  if (y.y >= r_) return chord(-r_, xc, integral_at_minus_r_, x.integral);
  const double a = y.half_width;  // where h(X) = |y|
  const double lo = -a;
  const bool x_inside = xc < a;
  const double hi = x_inside ? xc : a;
  // Middle band |X| <= a: integrand y + h.
  double area = 0.0;
  if (hi > lo)
    area += y.y * (hi - lo) + 0.5 * chord(lo, hi, y.integral_minus, x_inside ? x.integral : y.integral_plus);
  if (y.y > 0) {
    // Outer bands |X| > a, where the whole chord lies below y.
    const bool x_left = xc < -a;
    area += chord(-r_, x_left ? xc : -a, integral_at_minus_r_, x_left ? x.integral : y.integral_minus);
    if (xc > a) area += chord(a, xc, y.integral_plus, x.integral);
  }
  return area;
}

double CircleQuadrants::rectangle(const VerticalLine& x0, const VerticalLine& x1,
                                  const HorizontalLine& y0, const HorizontalLine& y1,
                                  double cell_area) const {
  return rectangle(quadrant(x0, y0), quadrant(x1, y0), quadrant(x0, y1), quadrant(x1, y1), cell_area);
}

double CircleQuadrants::rectangle(double q00, double q10, double q01, double q11, double cell_area) {
  const double area = q11 - q01 - q10 + q00;
  return std::clamp(area, 0.0, cell_area);
}

double circle_rectangle_area(double cx, double cy, double r, double x0, double y0, double x1,
                             double y1) {
  if (x1 <= cx - r || x0 >= cx + r || y1 <= cy - r || y0 >= cy + r) return 0.0;
  const CircleQuadrants q(r);
  return q.rectangle(q.vertical(x0 - cx), q.vertical(x1 - cx), q.horizontal(y0 - cy),
                     q.horizontal(y1 - cy), (x1 - x0) * (y1 - y0));
}

}  // namespace pf::imb
