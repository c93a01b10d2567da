// Exact area of a circle inside an axis-aligned rectangle (the IMB solid fraction,
// docs/method.md section 5).
#pragma once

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

}  // namespace pf::imb
