// The D2Q9 velocity set, weights and equilibrium (docs/method.md section 3).
#pragma once

#include <array>

namespace pf::lbm {

inline constexpr int kQ = 9;
// Column i of E in docs/method.md: rest, the four axis directions, the four diagonals.
inline constexpr std::array<int, kQ> kCx = {0, 1, 0, -1, 0, 1, -1, -1, 1};
inline constexpr std::array<int, kQ> kCy = {0, 0, 1, 0, -1, 1, 1, -1, -1};
inline constexpr std::array<double, kQ> kWeight = {4.0 / 9,  1.0 / 9,  1.0 / 9,
                                                   1.0 / 9,  1.0 / 9,  1.0 / 36,
                                                   1.0 / 36, 1.0 / 36, 1.0 / 36};
inline constexpr std::array<int, kQ> kOpposite = {0, 3, 4, 1, 2, 7, 8, 5, 6};
// The direction with the same x and the opposite y component (specular reflection).
inline constexpr std::array<int, kQ> kMirrorY = {0, 1, 4, 3, 2, 8, 7, 6, 5};
inline constexpr double kCs2 = 1.0 / 3.0;

// The same set as a lattice descriptor, for the lattice-generic operators of
// lattice_collision.hpp (the 2D kernel keeps its hand-expanded collision.hpp).
struct D2Q9 {
  static constexpr int kD = 2;
  static constexpr int kQ = 9;
  static constexpr double kCs2 = 1.0 / 3.0;
  static constexpr std::array<std::array<int, 2>, kQ> kC = {
      {{0, 0}, {1, 0}, {0, 1}, {-1, 0}, {0, -1}, {1, 1}, {-1, 1}, {-1, -1}, {1, -1}}};
  static constexpr std::array<double, kQ> kWeight = lbm::kWeight;
  static constexpr int opposite(int i) { return kOpposite[i]; }
};

// f_eq_i = w_i rho [1 + 3 c.u + 4.5 (c.u)^2 - 1.5 u.u]
inline double equilibrium(int i, double rho, double ux, double uy) {
  const double cu = kCx[i] * ux + kCy[i] * uy;
  return kWeight[i] * rho * (1.0 + 3.0 * cu + 4.5 * cu * cu - 1.5 * (ux * ux + uy * uy));
}

}  // namespace pf::lbm
