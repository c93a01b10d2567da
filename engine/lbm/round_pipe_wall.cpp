// The cross-section's wall geometry (see round_pipe_wall.hpp).
#include "engine/lbm/round_pipe_wall.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pf::lbm {

double PipeCrossSection::radial_distance(int j, int k) const {
  const double y = j + 0.5 - centre, z = k + 0.5 - centre;
  return std::sqrt(y * y + z * z);
}

bool PipeCrossSection::is_fluid(int j, int k) const {
  if (j < 0 || k < 0 || j >= n || k >= n) return false;
  if (shape == CrossSectionShape::kSquare)
    return std::max(std::abs(j + 0.5 - centre), std::abs(k + 0.5 - centre)) < radius;
  return radial_distance(j, k) < radius;
}

double PipeCrossSection::link_fraction(int j, int k, int cy, int cz) const {
  const double py = j + 0.5 - centre, pz = k + 0.5 - centre;
  if (shape == CrossSectionShape::kSquare) {
    // The first of the flat walls the link reaches: along each axis it moves
    // one cell (|c| = 1) towards the wall at +-radius.
    double q = std::numeric_limits<double>::infinity();
    if (cy != 0) q = std::min(q, radius - cy * py);
    if (cz != 0) q = std::min(q, radius - cz * pz);
    return q;
  }
  // |p + q d| = R in the cross-section, p the cell centre off the axis and d
  // the link's (y, z) part; the root in (0, 1] since p is inside, p + d outside.
  const double dd = cy * cy + cz * cz, pd = py * cy + pz * cz;
  const double pp = py * py + pz * pz;
  const double r2 = radius * radius;
  return (-pd + std::sqrt(pd * pd - dd * (pp - r2))) / dd;
}

PipeCrossSection round_pipe_cross_section(double diameter) {
  PipeCrossSection s;
  s.n = static_cast<int>(std::ceil(diameter)) + 2;
  s.radius = 0.5 * diameter;
  s.centre = 0.5 * s.n;
  return s;
}

PipeCrossSection square_duct_cross_section(int cells) {
  PipeCrossSection s;
  s.n = cells + 2;
  s.radius = 0.5 * cells;
  s.centre = 0.5 * s.n;
  s.shape = CrossSectionShape::kSquare;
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
        links.push_back({j, k, i, section.link_fraction(j, k, cy, cz)});
      }
    }
  }
  return links;
}

}  // namespace pf::lbm
