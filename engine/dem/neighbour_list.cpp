// Verlet list over the cell grid (see neighbour_list.hpp).
#include "engine/dem/neighbour_list.hpp"

#include <algorithm>
#include <limits>

namespace pf::dem {

bool NeighbourList::needs_build(std::span<const Disk> disks, const Domain& domain) const {
  if (built_at_m_.size() != disks.size()) return true;
  const double limit2 = 0.25 * skin_m_ * skin_m_;
  for (std::size_t i = 0; i < disks.size(); ++i) {
    Eigen::Vector2d moved = disks[i].position_m - built_at_m_[i];
    if (domain.periodic_x) moved.x() = minimum_image(moved.x(), domain.length_m);
    if (!(moved.squaredNorm() <= limit2)) return true;  // also NaN
  }
  return false;
}

const std::vector<IndexPair>& NeighbourList::pairs(std::span<const Disk> disks,
                                                   const Domain& domain) {
  if (!needs_build(disks, domain)) return pairs_;
  double smallest_radius_m = std::numeric_limits<double>::infinity();
  for (const Disk& disk : disks) smallest_radius_m = std::min(smallest_radius_m, disk.radius_m);
  skin_m_ = disks.empty() ? 0.0 : skin_radii_ * smallest_radius_m;
  pairs_ = cells_.find_pairs(disks, domain, skin_m_);
  built_at_m_.resize(disks.size());
  for (std::size_t i = 0; i < disks.size(); ++i) built_at_m_[i] = disks[i].position_m;
  ++builds_;
  return pairs_;
}

}  // namespace pf::dem
