// Verlet list over the cell grid (see neighbour_list.hpp).
#include "engine/dem/neighbour_list.hpp"

#include <algorithm>
#include <limits>

namespace pf::dem {

template <class Body>
bool BasicNeighbourList<Body>::needs_build(std::span<const Body> bodies,
                                           const Region& region) const {
  if (built_at_m_.size() != bodies.size()) return true;
  const double limit2 = 0.25 * skin_m_ * skin_m_;
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const Position moved =
        separation(built_at_m_[i], bodies[i].position_m, region.periodic_x, region.length_m);
    if (!(moved.squaredNorm() <= limit2)) return true;  // also NaN
  }
  return false;
}

template <class Body>
const std::vector<IndexPair>& BasicNeighbourList<Body>::pairs(std::span<const Body> bodies,
                                                              const Region& region) {
  if (!needs_build(bodies, region)) return pairs_;
  double smallest_radius_m = std::numeric_limits<double>::infinity();
  for (const Body& body : bodies) smallest_radius_m = std::min(smallest_radius_m, body.radius_m);
  skin_m_ = bodies.empty() ? 0.0 : skin_radii_ * smallest_radius_m;
  pairs_ = cells_.find_pairs(bodies, region, skin_m_);
  built_at_m_.resize(bodies.size());
  for (std::size_t i = 0; i < bodies.size(); ++i) built_at_m_[i] = bodies[i].position_m;
  ++builds_;
  return pairs_;
}

template class BasicNeighbourList<Disk>;
template class BasicNeighbourList<Sphere>;

}  // namespace pf::dem
