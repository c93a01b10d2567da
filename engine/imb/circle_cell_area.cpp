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

double circle_rectangle_area(double cx, double cy, double r, double x0, double y0, double x1,
                             double y1) {
  if (x1 <= cx - r || x0 >= cx + r || y1 <= cy - r || y0 >= cy + r) return 0.0;
  const CircleQuadrants q(r);
  return q.rectangle(q.vertical(x0 - cx), q.vertical(x1 - cx), q.horizontal(y0 - cy),
                     q.horizontal(y1 - cy), (x1 - x0) * (y1 - y0));
}

}  // namespace pf::imb
