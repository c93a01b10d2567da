// Round pipe wall geometry (see round_pipe_wall.hpp).
#include "engine/lbm/round_pipe_wall.hpp"

#include <cmath>

namespace pf::lbm {

double PipeCrossSection::radial_distance(int j, int k) const {
  const double y = j + 0.5 - centre, z = k + 0.5 - centre;
  return std::sqrt(y * y + z * z);
}

bool PipeCrossSection::is_fluid(int j, int k) const {
  if (j < 0 || k < 0 || j >= n || k >= n) return false;
  return radial_distance(j, k) < radius;
}

PipeCrossSection round_pipe_cross_section(double diameter) {
  PipeCrossSection s;
  s.n = static_cast<int>(std::ceil(diameter)) + 2;
  s.radius = 0.5 * diameter;
  s.centre = 0.5 * s.n;
  return s;
}

std::vector<WallLink> wall_links(const PipeCrossSection& section) {
  std::vector<WallLink> links;
  for (int k = 0; k < section.n; ++k) {
    for (int j = 0; j < section.n; ++j) {
      if (!section.is_fluid(j, k)) continue;
      for (int i = 1; i < D3Q19::kQ; ++i) {
        const int cy = D3Q19::kC[i][1], cz = D3Q19::kC[i][2];
        if (cy == 0 && cz == 0) continue;  // along the axis: never reaches the wall
        if (section.is_fluid(j + cy, k + cz)) continue;
        // |p + q d| = R in the cross-section, p the cell centre off the axis and d
        // the link's (y, z) part; the root in (0, 1] since p is inside, p + d outside.
        const double py = j + 0.5 - section.centre, pz = k + 0.5 - section.centre;
        const double dd = cy * cy + cz * cz, pd = py * cy + pz * cz;
        const double pp = py * py + pz * pz;
        const double r2 = section.radius * section.radius;
        const double q = (-pd + std::sqrt(pd * pd - dd * (pp - r2))) / dd;
        links.push_back({j, k, i, q});
      }
    }
  }
  return links;
}

}  // namespace pf::lbm
