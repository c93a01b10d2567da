// The D3Q19 velocity set and weights (docs/method.md section 9), as a lattice
// descriptor for the lattice-generic operators of lattice_collision.hpp.
#pragma once

#include <array>

namespace pf::lbm {

struct D3Q19 {
  static constexpr int kD = 3;
  static constexpr int kQ = 19;
  static constexpr double kCs2 = 1.0 / 3.0;
  // Rest, the six axis directions, the twelve edge diagonals; each direction
  // is followed by its opposite, so opposite(i) pairs 2k-1 with 2k.
  static constexpr std::array<std::array<int, 3>, kQ> kC = {{{0, 0, 0},
                                                             {1, 0, 0}, {-1, 0, 0},
                                                             {0, 1, 0}, {0, -1, 0},
                                                             {0, 0, 1}, {0, 0, -1},
                                                             {1, 1, 0}, {-1, -1, 0},
                                                             {1, -1, 0}, {-1, 1, 0},
                                                             {1, 0, 1}, {-1, 0, -1},
                                                             {1, 0, -1}, {-1, 0, 1},
                                                             {0, 1, 1}, {0, -1, -1},
                                                             {0, 1, -1}, {0, -1, 1}}};
  static constexpr std::array<double, kQ> kWeight = {
      1.0 / 3,  1.0 / 18, 1.0 / 18, 1.0 / 18, 1.0 / 18, 1.0 / 18, 1.0 / 18,
      1.0 / 36, 1.0 / 36, 1.0 / 36, 1.0 / 36, 1.0 / 36, 1.0 / 36,
      1.0 / 36, 1.0 / 36, 1.0 / 36, 1.0 / 36, 1.0 / 36, 1.0 / 36};
  static constexpr int opposite(int i) { return i == 0 ? 0 : (i % 2 == 1 ? i + 1 : i - 1); }
};

}  // namespace pf::lbm
