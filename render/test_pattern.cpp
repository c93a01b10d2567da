// TestPattern: u(y) = U_max (1 - |2y/H - 1|)^(1/7) (the 1/7 power law of turbulent pipe flow,
// U_max = 8/7 V so that the mean is V), plus a Lamb-Oseen-like vortex (core 8 mm) drifting at V.
#include "render/test_pattern.hpp"

#include <cmath>

namespace pf::render {

TestPattern::TestPattern(const TestPatternOptions& o) {
  const int nx = o.nx, ny = o.ny;
  const double L = nx * o.dx_m, H = ny * o.dx_m, V = o.flow_velocity_m_s;
  const double u_max = 8.0 / 7.0 * V;
  const double xc = std::fmod(0.3 * L + V * o.time_s, L), yc = 0.55 * H;
  const double core = 0.08 * H, gamma = 0.6 * V * core;  // vortex peak speed about 0.3 V
  const std::size_t n = std::size_t(nx) * ny;
  ux.resize(n);
  uy.resize(n);
  density.assign(n, 1000.0);
  solid_fraction.assign(n, 0.0);
  for (int j = 0; j < ny; ++j) {
    const double y = (j + 0.5) * o.dx_m;
    const double base = u_max * std::pow(std::max(0.0, 1 - std::abs(2 * y / H - 1)), 1.0 / 7.0);
    for (int i = 0; i < nx; ++i) {
      double x = (i + 0.5) * o.dx_m, rx = x - xc;
      rx -= L * std::round(rx / L);
      const double ry = y - yc, r2 = rx * rx + ry * ry + 1e-12;
      const double ut = gamma / r2 * (1 - std::exp(-r2 / (core * core)));  // u_theta / r
      ux[std::size_t(j) * nx + i] = base - ut * ry;
      uy[std::size_t(j) * nx + i] = ut * rx;
    }
  }
  frame.scene_name = "test_pattern";
  frame.time_s = o.time_s;
  frame.flow_velocity_m_s = V;
  frame.nx = nx;
  frame.ny = ny;
  frame.dx_m = o.dx_m;
  frame.ux_m_s = ux;
  frame.uy_m_s = uy;
  frame.density_kg_m3 = density;
  frame.solid_fraction = solid_fraction;
  // The field's mean is V (the vortex adds none); the bulk velocity drops 10 % over ~0.1 s as if
  // the beads took momentum, so that its curve is not flat.
  frame.bulk_velocity_m_s = V * (1 - 0.1 * (1 - std::exp(-o.time_s / 0.1)));
  frame.reference_profile_name = "1/7 power law";
  for (int j = 0; j < ny; ++j) {
    const double y = (j + 0.5) * o.dx_m;
    frame.reference_profile_m_s.push_back(
        u_max * std::pow(std::max(0.0, 1 - std::abs(2 * y / H - 1)), 1.0 / 7.0));
  }
  if (!o.particles) return;
  // Five beads of 12-20 mm, saltation orders 0..4; the last one straddles the periodic seam.
  struct P { double x, y, d; int order; };
  const P beads[] = {{0.10, 0.0060, 0.012, 0}, {0.20, 0.0300, 0.016, 1}, {0.28, 0.0700, 0.014, 2},
                     {0.38, 0.0100, 0.020, 3}, {0.495, 0.0450, 0.018, 4}};
  int id = 0;
  for (const P& b : beads) {
    const double scale = L / 0.5;
    const double x = std::fmod(b.x * scale + 0.6 * V * o.time_s, L);
    ParticleGlyph g{id, x, b.y * H / 0.1, b.d / 2, b.order, 0.6 * V, 0};
    g.lift_m = g.y_m - g.radius_m;
    if (b.order > 0) g.first_saltation_time_s = 0.05 * b.order;
    if (o.beads_in_time) {
      g.vx_m_s = V * (0.3 + 0.1 * id) * (1 - std::exp(-o.time_s / 0.08));
      if (o.time_s < g.first_saltation_time_s) {
        g.saltation_order = 0;
        g.first_saltation_time_s = -1;
      }
    }
    frame.particles.push_back(g);
    ++id;
  }
  // Solid fraction 1 inside each bead, for the .vti output.
  for (const ParticleGlyph& p : frame.particles) {
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i) {
        double rx = (i + 0.5) * o.dx_m - p.x_m;
        rx -= L * std::round(rx / L);
        const double ry = (j + 0.5) * o.dx_m - p.y_m;
        if (rx * rx + ry * ry < p.radius_m * p.radius_m) solid_fraction[std::size_t(j) * nx + i] = 1;
      }
    }
  }
}

}  // namespace pf::render
