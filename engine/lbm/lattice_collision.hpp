// Lattice-generic collision: BGK and regularized BGK with the closed-form
// Smagorinsky LES and Guo forcing, for any second-order lattice descriptor L
// (L::kD, L::kQ, L::kC, L::kWeight, L::kCs2 = 1/3; d3q19.hpp, d2q9.hpp).
//
// The same operators and the same Hermite form as collision.hpp (docs/method.md
// section 3): every term is a second-order Hermite polynomial in c_i, so a
// post-collision population is w_i [a + 3 c_i.J + 4.5 Q_i:S], Q_i = c_i c_i - I/3.
// collision.hpp is D2Q9's hand-expanded copy of these formulas for the 2D
// kernel's speed; tests/engine/lbm/lattice_collision_test.cpp checks that this
// generic form, instantiated for D2Q9, gives its results to round-off.
// The pieces are always inlined: in the 3D kernel's large row functions GCC
// otherwise left some of them as calls.
//
// Every sum over directions and components skips the terms whose lattice
// coefficient c_ia (or c_ia c_ib) is zero. The loops are unrolled, so each test
// is a compile-time constant; without it GCC must keep every 0 * x (IEEE: x may
// be infinite, or -0), which was most of a D3Q19 cell's arithmetic. Adding a
// zero term leaves a finite sum's value unchanged and c = +-1 multiplies
// exactly, so the results are the same bits as the full sums'.
#pragma once

#include <array>
#include <cmath>

#include "engine/lbm/collision.hpp"

namespace pf::lbm {

template <int kD>
using Vector = std::array<double, kD>;
template <int kD>
using Tensor = std::array<std::array<double, kD>, kD>;  // symmetric, stored full

// Density and (Guo half-force shifted) velocity u = sum c f / rho + g / 2.
template <class L>
struct Moments {
  double rho;
  double inv_rho;
  Vector<L::kD> u;
};

template <class L>
[[gnu::always_inline]] inline Moments<L> lattice_moments(const double (&f)[L::kQ], const Vector<L::kD>& accel) {
  double rho = 0;
  Vector<L::kD> j{};
#pragma GCC unroll 32
  for (int i = 0; i < L::kQ; ++i) {
    rho += f[i];
#pragma GCC unroll 32
    for (int a = 0; a < L::kD; ++a)
      if (L::kC[i][a] != 0) j[a] += L::kC[i][a] * f[i];
  }
  // Member by member: a brace-initialised u is a block store that stops a
  // loop over cells from vectorizing.
  Moments<L> m;
  m.rho = rho;
  m.inv_rho = 1.0 / rho;
#pragma GCC unroll 32
  for (int a = 0; a < L::kD; ++a) m.u[a] = j[a] * m.inv_rho + 0.5 * accel[a];
  return m;
}

// Pi_ab = sum_i c_ia c_ib f_i - rho (u_a u_b + c_s^2 delta_ab): the
// equilibrium's second moment is exactly rho (u u + c_s^2 I) on these lattices.
template <class L>
[[gnu::always_inline]] inline Tensor<L::kD> lattice_stress_neq(const double (&f)[L::kQ], const Moments<L>& m) {
  Tensor<L::kD> pi{};
#pragma GCC unroll 32
  for (int i = 0; i < L::kQ; ++i)
#pragma GCC unroll 32
    for (int a = 0; a < L::kD; ++a)
#pragma GCC unroll 32
      for (int b = a; b < L::kD; ++b)
        if (L::kC[i][a] * L::kC[i][b] != 0) pi[a][b] += L::kC[i][a] * L::kC[i][b] * f[i];
#pragma GCC unroll 32
  for (int a = 0; a < L::kD; ++a) {
#pragma GCC unroll 32
    for (int b = a; b < L::kD; ++b) {
      pi[a][b] -= m.rho * (a == b ? m.u[a] * m.u[b] + L::kCs2 : m.u[a] * m.u[b]);
      pi[b][a] = pi[a][b];
    }
  }
  return pi;
}

// The closed-form Smagorinsky relaxation of collision.hpp (Hou et al. 1996):
// tau* = (tau0 + sqrt(tau0^2 + 18 C_s^2 sqrt(2 Pi:Pi) / rho)) / 2, with
// les_coefficient = 18 C_s^2; the formula holds on any lattice with c_s^2 = 1/3.
// P is a Tensor<kD> or a plain array.
template <int kD, class P>
[[gnu::always_inline]] inline double lattice_stress_norm(const P& pi) {
  double pi_pi = 0;
#pragma GCC unroll 32
  for (int a = 0; a < kD; ++a)
#pragma GCC unroll 32
    for (int b = 0; b < kD; ++b) pi_pi += pi[a][b] * pi[a][b];
  return std::sqrt(2.0 * pi_pi);
}
template <int kD>
[[gnu::always_inline]] inline LesRelaxation lattice_smagorinsky_relaxation(double tau0, double les_coefficient,
                                                                           const Tensor<kD>& pi, double inv_rho) {
  return smagorinsky_relaxation_from_norm(tau0, les_coefficient, lattice_stress_norm<kD>(pi), inv_rho);
}

// The same tau* straight from a cell's populations, as lattice_collide
// computes it (the 3D IMB's relaxation time of a covered cell).
template <class L>
[[gnu::always_inline]] inline LesRelaxation lattice_les_relaxation(const double (&f)[L::kQ],
                                                                   const Vector<L::kD>& accel,
                                                                   double tau0, double les_coefficient) {
  const Moments<L> m = lattice_moments<L>(f, accel);
  return lattice_smagorinsky_relaxation<L::kD>(tau0, les_coefficient, lattice_stress_neq<L>(f, m), m.inv_rho);
}

// f_i = keep f_i + w_i [a + 3 c_i.J + 4.5 (c_i c_i - I/3):S] for every direction;
// without kKeep f_i = w_i [...] (keep = 0, whose 0 * f_i the compiler must keep).
template <class L, bool kKeep>
[[gnu::always_inline]] inline void lattice_hermite_populations(double (&f)[L::kQ], double keep, double a,
                                        const Vector<L::kD>& j, const Tensor<L::kD>& s) {
  double trace = 0;
#pragma GCC unroll 32
  for (int d = 0; d < L::kD; ++d) trace += s[d][d];
#pragma GCC unroll 32
  for (int i = 0; i < L::kQ; ++i) {
    double cj = 0, ccs = 0;
#pragma GCC unroll 32
    for (int d = 0; d < L::kD; ++d) {
      if (L::kC[i][d] != 0) cj += L::kC[i][d] * j[d];
#pragma GCC unroll 32
      for (int e = 0; e < L::kD; ++e)
        if (L::kC[i][d] * L::kC[i][e] != 0) ccs += L::kC[i][d] * L::kC[i][e] * s[d][e];
    }
    const double hermite = L::kWeight[i] * (a + 3.0 * cj + 4.5 * (ccs - L::kCs2 * trace));
    f[i] = kKeep ? keep * f[i] + hermite : hermite;
  }
}

// What a collision leaves besides the populations.
template <class L>
struct LatticeCollided {
  double rho;
  Vector<L::kD> u;  // with the Guo half-force shift
  double tau;       // tau* with LES, tau0 without
};

// Collides one cell in place, exactly as collide_cell() of collision.hpp:
//   regularized: f_i = f_eq_i + (1 - omega) f_neq_i^(2) + (1 - omega/2) S_i
//   BGK:         f_i = (1 - omega) f_i + omega f_eq_i + (1 - omega/2) S_i
// accel is the body-force acceleration, les_coefficient = 18 C_s^2.
template <class L, CollisionOperator kOp, bool kLes, bool kForce>
[[gnu::always_inline]] inline LatticeCollided<L> lattice_collide(double (&f)[L::kQ], const RowRelaxation& relaxation,
                                          double les_coefficient, const Vector<L::kD>& accel) {
  constexpr int kD = L::kD;
  Vector<kD> g{};
  if constexpr (kForce) g = accel;
  const Moments<L> m = lattice_moments<L>(f, g);
  double omega = relaxation.omega0;
  double tau = relaxation.tau0;
  Tensor<kD> pi{};
  if constexpr (kLes || kOp == CollisionOperator::kRegularized) pi = lattice_stress_neq<L>(f, m);
  if constexpr (kLes) {
    const LesRelaxation les = lattice_smagorinsky_relaxation<kD>(relaxation.tau0, les_coefficient, pi, m.inv_rho);
    tau = les.tau;
    omega = les.omega;
  }
  // Guo's source: first moment F = rho g, second moment u F + F u, weighted (1 - omega/2).
  // Without a force its zero terms are left out (the same bits, as above).
  const double source = kForce ? 1.0 - 0.5 * omega : 0.0;
  Vector<kD> j{}, force{};
#pragma GCC unroll 32
  for (int a = 0; a < kD; ++a) {
    j[a] = m.rho * m.u[a];
    force[a] = source * m.rho * g[a];
  }
  Tensor<kD> s{};
  Vector<kD> first{};
  if constexpr (kOp == CollisionOperator::kRegularized) {
    // As in collision.hpp: the first-order part -F/2 of f - f_eq(u) is kept, not projected away.
    const double keep = 1.0 - omega;
    const double half_force = kForce ? 0.5 * keep : 0.0;
#pragma GCC unroll 32
    for (int a = 0; a < kD; ++a) {
      first[a] = kForce ? j[a] - half_force * m.rho * g[a] + force[a] : j[a];
#pragma GCC unroll 32
      for (int b = 0; b < kD; ++b) {
        s[a][b] = m.u[a] * j[b] + keep * pi[a][b];
        if constexpr (kForce) s[a][b] = s[a][b] + m.u[a] * force[b] + m.u[b] * force[a];
      }
    }
    lattice_hermite_populations<L, false>(f, 0.0, m.rho, first, s);
  } else {
#pragma GCC unroll 32
    for (int a = 0; a < kD; ++a) {
      first[a] = kForce ? omega * j[a] + force[a] : omega * j[a];
#pragma GCC unroll 32
      for (int b = 0; b < kD; ++b) {
        s[a][b] = omega * m.u[a] * j[b];
        if constexpr (kForce) s[a][b] = s[a][b] + m.u[a] * force[b] + m.u[b] * force[a];
      }
    }
    lattice_hermite_populations<L, true>(f, 1.0 - omega, omega * m.rho, first, s);
  }
  // Member by member, as in lattice_moments.
  LatticeCollided<L> out;
  out.rho = m.rho;
#pragma GCC unroll 32
  for (int a = 0; a < kD; ++a) out.u[a] = m.u[a];
  out.tau = tau;
  return out;
}

// f_eq_i = w_i rho [1 + 3 c.u + 4.5 (c.u)^2 - 1.5 u.u]
template <class L>
inline double lattice_equilibrium(int i, double rho, const Vector<L::kD>& u) {
  double cu = 0, uu = 0;
#pragma GCC unroll 32
  for (int a = 0; a < L::kD; ++a) {
    cu += L::kC[i][a] * u[a];
    uu += u[a] * u[a];
  }
  return L::kWeight[i] * rho * (1.0 + 3.0 * cu + 4.5 * cu * cu - 1.5 * uu);
}

}  // namespace pf::lbm
