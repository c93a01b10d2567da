// Per-cell collision operators: BGK and regularized BGK, each with optional
// Smagorinsky LES and Guo forcing (docs/method.md section 3). Pure inline functions
// so the fused kernel and the IMB coupling share one definition.
//
// The operators are evaluated in Hermite form: every D2Q9 term involved (the
// second-order equilibrium, the regularized non-equilibrium part and Guo's
// source) is a second-order Hermite polynomial in c_i, so the post-collision
// population is w_i [a + 3 c_i.J + 4.5 Q_i:S], Q_i = c_i c_i - c_s^2 I, with
// one zeroth, first and second moment per cell instead of 9 equilibria, 9
// non-equilibria and 9 source terms. tests/engine/lbm/collision_form_test.cpp
// checks it against the per-direction form of method.md to round-off.
// The functions a kernel loop calls are always inlined: GCC's own limits
// left relax_populations out of line in the covered cells' loop, which then
// ran scalar and cost the dense bed 1.7x a step.
#pragma once

#include <cmath>

#include "engine/lbm/d2q9.hpp"

namespace pf::lbm {

enum class CollisionOperator { kBgk, kRegularized };

struct CollisionParameters {
  CollisionOperator op = CollisionOperator::kRegularized;
  double tau0 = 0.8;                // molecular relaxation time, 3 nu + 1/2 (lattice units)
  double smagorinsky_constant = 0;  // C_s; 0 switches the LES off exactly
};

// The base relaxation of one lattice row: tau0 and 1/tau0 (a near-wall model
// may give each row its own; uniform otherwise).
struct RowRelaxation {
  double tau0;
  double omega0;
};

// Cell moments from (streamed) populations. The body force is an
// acceleration g (force density F = rho g), so the Guo half-force shift
// u = (sum c f + F/2) / rho becomes u = sum c f / rho + g/2.
struct CellMoments {
  double rho;
  double ux;
  double uy;
  double inv_rho;  // 1 / rho, computed once for the LES
};

[[gnu::always_inline]] inline CellMoments cell_moments(const double (&f)[kQ], double accel_x, double accel_y) {
  const double rho = f[0] + f[1] + f[2] + f[3] + f[4] + f[5] + f[6] + f[7] + f[8];
  const double jx = f[1] - f[3] + f[5] - f[6] - f[7] + f[8];
  const double jy = f[2] - f[4] + f[5] + f[6] - f[7] - f[8];
  const double inv_rho = 1.0 / rho;
  return {rho, jx * inv_rho + 0.5 * accel_x, jy * inv_rho + 0.5 * accel_y, inv_rho};
}

// Non-equilibrium momentum flux Pi_ab = sum_i c_ia c_ib (f_i - f_eq_i).
struct StressNeq {
  double xx;
  double xy;
  double yy;
};

// Pi from the populations' second moment: the D2Q9 equilibrium's is exactly
// rho (u_a u_b + c_s^2 delta_ab), so no per-direction equilibrium is needed.
[[gnu::always_inline]] inline StressNeq stress_neq(const double (&f)[kQ], const CellMoments& m) {
  const double diagonals = f[5] + f[6] + f[7] + f[8];
  return {f[1] + f[3] + diagonals - m.rho * (m.ux * m.ux + kCs2),
          f[5] - f[6] + f[7] - f[8] - m.rho * m.ux * m.uy,
          f[2] + f[4] + diagonals - m.rho * (m.uy * m.uy + kCs2)};
}

// Total relaxation time of the one-parameter Smagorinsky model in closed form
// (Hou et al. 1996, Yu et al. 2005): tau* = (tau0 + sqrt(tau0^2 + 18 C_s^2 Q / rho)) / 2,
// Q = sqrt(2 Pi:Pi). This is OpenLB's 18 sqrt(2) C_s^2 |Pi| convention (filter
// width one lattice spacing). With C_s = 0 it returns tau0 exactly, because
// IEEE sqrt(tau0 * tau0) == tau0. The reference the kernel's form is tested against.
inline double smagorinsky_tau_inv_rho(double tau0, double cs, const StressNeq& pi, double inv_rho) {
  const double pi_pi = pi.xx * pi.xx + pi.yy * pi.yy + 2.0 * pi.xy * pi.xy;
  const double q = std::sqrt(2.0 * pi_pi);
  return 0.5 * (tau0 + std::sqrt(tau0 * tau0 + 18.0 * cs * cs * q * inv_rho));
}
inline double smagorinsky_tau(double tau0, double cs, const StressNeq& pi, double rho) {
  return smagorinsky_tau_inv_rho(tau0, cs, pi, 1.0 / rho);
}

// The kernel's form of the same closed form: the per-run constants
// 18 C_s^2 and tau0^2 are hoisted, 2 Pi:Pi is formed with its factor folded
// in, and 1/tau* is returned directly (the collision needs omega, the IMB tau*).
struct LesRelaxation {
  double tau;
  double omega;
};
// The closed form from Q = sqrt(2 Pi:Pi), shared by the 2D and 3D kernels.
[[gnu::always_inline]] inline LesRelaxation smagorinsky_relaxation_from_norm(double tau0, double les_coefficient,
                                                      double stress_norm, double inv_rho) {
  const double twice_tau = tau0 + std::sqrt(tau0 * tau0 + les_coefficient * stress_norm * inv_rho);
  return {0.5 * twice_tau, 2.0 / twice_tau};
}
[[gnu::always_inline]] inline LesRelaxation smagorinsky_relaxation(const RowRelaxation& row, double les_coefficient,
                                            const StressNeq& pi, double inv_rho) {
  const double two_pi_pi = 2.0 * (pi.xx * pi.xx + pi.yy * pi.yy) + 4.0 * pi.xy * pi.xy;
  return smagorinsky_relaxation_from_norm(row.tau0, les_coefficient, std::sqrt(two_pi_pi), inv_rho);
}

// Evaluates w_i [a + 3 c_i.(jx, jy) + 4.5 Q_i:S] for all nine directions and
// adds it to keep * f_i; without kKeep it replaces f_i (not 0 * f_i, which
// IEEE arithmetic would make the compiler load and multiply).
template <bool kKeep>
[[gnu::always_inline]] inline void hermite_populations(double (&f)[kQ], double keep, double a, double jx, double jy,
                                double sxx, double sxy, double syy) {
  constexpr double kRest = 4.0 / 9, kAxis = 1.0 / 9, kDiagonal = 1.0 / 36;
  const double trace = sxx + syy;
  const double rest = a - 1.5 * trace;
  const double axis_x = a + 3.0 * sxx - 1.5 * syy;
  const double axis_y = a + 3.0 * syy - 1.5 * sxx;
  const double diagonal = a + 3.0 * trace;
  const double jx3 = 3.0 * jx, jy3 = 3.0 * jy, sxy9 = 9.0 * sxy;
  const double h[kQ] = {kRest * rest,
                        kAxis * (axis_x + jx3),
                        kAxis * (axis_y + jy3),
                        kAxis * (axis_x - jx3),
                        kAxis * (axis_y - jy3),
                        kDiagonal * (diagonal + jx3 + jy3 + sxy9),
                        kDiagonal * (diagonal - jx3 + jy3 - sxy9),
                        kDiagonal * (diagonal - jx3 - jy3 + sxy9),
                        kDiagonal * (diagonal + jx3 - jy3 - sxy9)};
  for (int i = 0; i < kQ; ++i) f[i] = kKeep ? keep * f[i] + h[i] : h[i];
}

// What a collision leaves behind besides the populations: the cell's moments
// (for the step totals and the IMB) and the relaxation time it used.
struct CollidedCell {
  double rho;
  double ux;  // with the Guo half-force shift
  double uy;
  double tau;  // tau* with LES, the row's tau0 without
};

// What the relaxation of a cell's populations starts from: its moments, its
// non-equilibrium stress (zero where the operator needs none) and the
// relaxation time, tau* with LES, the row's tau0 without. Everything a
// collision computes before it touches a population.
struct CellRelaxation {
  double rho;
  double ux;  // with the Guo half-force shift
  double uy;
  StressNeq pi;
  double tau;
  double omega;
};

// The first half of collide_cell (below): moments, stress and (kLes) the
// Smagorinsky relaxation of populations f. Member by member, so that a loop
// over cells that keeps the result in buffers still vectorizes.
template <CollisionOperator kOp, bool kLes, bool kForce>
[[gnu::always_inline]] inline CellRelaxation cell_relaxation(const double (&f)[kQ], const RowRelaxation row, double les_coefficient,
                                      double accel_x, double accel_y) {
  const CellMoments m = cell_moments(f, kForce ? accel_x : 0.0, kForce ? accel_y : 0.0);
  CellRelaxation r;
  r.rho = m.rho;
  r.ux = m.ux;
  r.uy = m.uy;
  r.pi = {0, 0, 0};
  r.tau = row.tau0;
  r.omega = row.omega0;
  if constexpr (kLes || kOp == CollisionOperator::kRegularized) r.pi = stress_neq(f, m);
  if constexpr (kLes) {
    const LesRelaxation les = smagorinsky_relaxation(row, les_coefficient, r.pi, m.inv_rho);
    r.tau = les.tau;
    r.omega = les.omega;
  }
  return r;
}

// The second half: relaxes populations f (for BGK the same f that r came
// from; the regularized operator reads only r) with r's moments, stress and
// omega, adding Guo's source for acceleration accel.
//   regularized: f_i = f_eq_i + (1 - omega) f_neq_i^(2) + (1 - omega/2) S_i
//   BGK:         f_i = (1 - omega) f_i + omega f_eq_i + (1 - omega/2) S_i
// in the Hermite form of the file comment.
template <CollisionOperator kOp, bool kForce>
[[gnu::always_inline]] inline void relax_populations(double (&f)[kQ], const CellRelaxation& r, double accel_x, double accel_y) {
  const double omega = r.omega;
  const double rho = r.rho, ux = r.ux, uy = r.uy;
  const double jx = rho * ux, jy = rho * uy;  // momentum with the half-force shift
  // Guo's source: first moment F, second moment u F + F u; F = rho g.
  double source = 0, fx = 0, fy = 0;
  if constexpr (kForce) {
    source = 1.0 - 0.5 * omega;
    fx = source * rho * accel_x;
    fy = source * rho * accel_y;
  }
  const double uux = ux * jx, uxy = ux * jy, uuy = uy * jy;  // rho u u
  if constexpr (kOp == CollisionOperator::kRegularized) {
    // With Guo forcing, f - f_eq(u) carries the first moment -F/2 (u is
    // shifted by F/2rho). Projecting it away would lose part of the force
    // every step (12% of the Poiseuille flow at tau = 0.8), so its first-order
    // term is kept: the first moment becomes j - (1 - omega) F/2 + (1 - omega/2) F.
    const double keep = 1.0 - omega;
    const double half_force = kForce ? 0.5 * keep : 0.0;
    hermite_populations<false>(f, 0.0, rho, jx - half_force * rho * accel_x + fx, jy - half_force * rho * accel_y + fy,
                        uux + keep * r.pi.xx + 2.0 * ux * fx, uxy + keep * r.pi.xy + ux * fy + uy * fx,
                        uuy + keep * r.pi.yy + 2.0 * uy * fy);
  } else {
    hermite_populations<true>(f, 1.0 - omega, omega * rho, omega * jx + fx, omega * jy + fy,
                        omega * uux + 2.0 * ux * fx, omega * uxy + ux * fy + uy * fx,
                        omega * uuy + 2.0 * uy * fy);
  }
}

// The Noble & Torczynski (1998) solid term of a partially saturated cell
// (docs/method.md section 5): blends it into the fluid collision f of the
// streamed populations `streamed`, whose moments r holds (u with the Guo
// half-force shift):
//   f_i = (1 - B) f_i + B (streamed_i + Omega_s_i),
//   Omega_s_i = streamed_-i - streamed_i + f_eq_i(rho, u_s) - f_eq_-i(rho, u),
// and returns the momentum the term gave the fluid, B sum_i Omega_s_i c_i.
// With B = 0 f is unchanged bit for bit. Unrolled, so that a loop over cells
// that calls it vectorizes.
struct SolidExchange {
  double x, y;
};
[[gnu::always_inline]] inline SolidExchange blend_solid_term(double (&f)[kQ], const double (&streamed)[kQ], const CellRelaxation& r,
                                      double weight, double solid_velocity_x, double solid_velocity_y) {
  double gained_x = 0, gained_y = 0;
#pragma GCC unroll 9
  for (int i = 0; i < kQ; ++i) {
    const int o = kOpposite[i];
    const double omega_s = streamed[o] - streamed[i] + equilibrium(i, r.rho, solid_velocity_x, solid_velocity_y) -
                           equilibrium(o, r.rho, r.ux, r.uy);
    f[i] = (1.0 - weight) * f[i] + weight * (streamed[i] + omega_s);
    gained_x += weight * omega_s * kCx[i];
    gained_y += weight * omega_s * kCy[i];
  }
  return {gained_x, gained_y};
}

// Collides one cell in place: post-collision populations replace f. accel is
// the body-force acceleration, les_coefficient = 18 C_s^2. The operators of
// relax_populations, with the relaxation of cell_relaxation.
// row is taken by value: the kernel builds it from scalars in its SIMD loop,
// and a reference to a loop-local would stop GCC from vectorizing the loop.
template <CollisionOperator kOp, bool kLes, bool kForce>
inline CollidedCell collide_cell(double (&f)[kQ], const RowRelaxation row, double les_coefficient,
                                 double accel_x, double accel_y) {
  const CellRelaxation r = cell_relaxation<kOp, kLes, kForce>(f, row, les_coefficient, accel_x, accel_y);
  relax_populations<kOp, kForce>(f, r, accel_x, accel_y);
  return {r.rho, r.ux, r.uy, r.tau};
}

}  // namespace pf::lbm
