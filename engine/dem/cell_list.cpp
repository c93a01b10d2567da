// Linked-cell contact detection (NBS) and its brute-force reference, in 2D and 3D.
#include "engine/dem/cell_list.hpp"

#include <algorithm>
#include <cmath>

namespace pf::dem {

CellBox<2> BodyRegion<Disk>::box(const Domain& domain) {
  CellBox<2> box;
  box.upper = {domain.length_m, domain.height_m};
  box.periodic_x = domain.periodic_x;
  return box;
}

CellBox<3> BodyRegion<Sphere>::box(const PipeDomain& domain) {
  CellBox<3> box;
  const Eigen::Vector2d& axis = domain.axis_yz_m;
  box.lower = {0.0, axis.x() - domain.radius_m, axis.y() - domain.radius_m};
  box.upper = {domain.length_m, axis.x() + domain.radius_m, axis.y() + domain.radius_m};
  box.periodic_x = domain.periodic_x;
  return box;
}

namespace {

template <class Body, int Dim>
bool within_reach(const Body& a, const Body& b, const CellBox<Dim>& box, double skin_m) {
  const double reach_m = a.radius_m + b.radius_m + skin_m;
  return separation(a.position_m, b.position_m, box.periodic_x, box.upper.x()).squaredNorm() <
         reach_m * reach_m;
}

int clamp_index(double coordinate_m, double cell_m, int cells) {
  const double index = std::floor(coordinate_m / cell_m);
  if (!(index >= 0.0)) return 0;  // also catches NaN
  return index >= cells ? cells - 1 : static_cast<int>(index);
}

}  // namespace

template <class Body>
const std::vector<IndexPair>& BasicCellList<Body>::find_pairs(std::span<const Body> bodies,
                                                              const Region& region, double skin_m) {
  pairs_.clear();
  const int count = static_cast<int>(bodies.size());
  if (count < 2) return pairs_;
  const CellBox<kDim> box = BodyRegion<Body>::box(region);

  double largest_diameter_m = 0.0;
  for (const Body& body : bodies)
    largest_diameter_m = std::max(largest_diameter_m, 2.0 * body.radius_m);
  const double reach_m = largest_diameter_m + skin_m;

  // Spacing >= reach, so touching bodies sit in the same or adjacent cells. With fewer than
  // three periodic columns the neighbours -1 and +1 coincide; one column avoids double counts.
  double cell_m[kDim];
  std::size_t total_cells = 1;
  for (int axis = 0; axis < kDim; ++axis) {
    const double extent_m = box.upper[axis] - box.lower[axis];
    cells_[axis] = std::max(1, static_cast<int>(std::floor(extent_m / reach_m)));
    if (axis == 0 && box.periodic_x && cells_[0] < 3) cells_[0] = 1;
    cell_m[axis] = extent_m / cells_[axis];
    total_cells *= static_cast<std::size_t>(cells_[axis]);
  }

  head_.assign(total_cells, -1);
  next_.resize(count);
  cell_of_.resize(count);
  for (int i = count - 1; i >= 0; --i) {
    const auto& x = bodies[i].position_m;
    int cell = 0;
    for (int axis = kDim - 1; axis >= 0; --axis) {
      double coordinate_m = x[axis] - box.lower[axis];
      if (axis == 0 && box.periodic_x) coordinate_m = wrap_x(x.x(), box.upper.x());
      cell = cell * cells_[axis] + clamp_index(coordinate_m, cell_m[axis], cells_[axis]);
    }
    cell_of_[i] = cell;
    next_[i] = head_[cell];
    head_[cell] = i;
  }

  // The 3^Dim neighbour cells (fewer along a single periodic column), each visited once.
  const int reach_x = cells_[0] == 1 ? 0 : 1;
  int neighbours = 1;
  for (int axis = 0; axis < kDim; ++axis) neighbours *= 3;
  for (int i = 0; i < count; ++i) {
    int own[kDim];
    for (int axis = 0, rest = cell_of_[i]; axis < kDim; ++axis) {
      own[axis] = rest % cells_[axis];
      rest /= cells_[axis];
    }
    candidates_.clear();
    for (int offset = 0; offset < neighbours; ++offset) {
      int cell = 0;
      bool inside = true;
      for (int axis = kDim - 1, code = offset; axis >= 0 && inside; --axis) {
        int power = 1;
        for (int a = 0; a < axis; ++a) power *= 3;
        const int shift = (code / power) % 3 - 1;
        if (axis == 0 && reach_x == 0 && shift != 0) {
          inside = false;
          break;
        }
        int index = own[axis] + shift;
        if (axis == 0 && box.periodic_x) {
          index = (index + cells_[0]) % cells_[0];
        } else if (index < 0 || index >= cells_[axis]) {
          inside = false;
          break;
        }
        cell = cell * cells_[axis] + index;
      }
      if (!inside) continue;
      // Each pair once: from its smaller index.
      for (int j = head_[cell]; j >= 0; j = next_[j]) {
        if (j > i && within_reach(bodies[i], bodies[j], box, skin_m)) candidates_.push_back(j);
      }
    }
    std::sort(candidates_.begin(), candidates_.end());  // a handful: keeps the pairs sorted
    for (const int j : candidates_) pairs_.push_back({i, j});
  }
  return pairs_;
}

template <class Body>
std::vector<IndexPair> find_pairs_brute_force(std::span<const Body> bodies,
                                              const typename BodyRegion<Body>::Region& region,
                                              double skin_m) {
  const auto box = BodyRegion<Body>::box(region);
  std::vector<IndexPair> pairs;
  const int count = static_cast<int>(bodies.size());
  for (int i = 0; i < count; ++i) {
    for (int j = i + 1; j < count; ++j) {
      if (within_reach(bodies[i], bodies[j], box, skin_m)) pairs.push_back({i, j});
    }
  }
  return pairs;
}

template class BasicCellList<Disk>;
template class BasicCellList<Sphere>;
template std::vector<IndexPair> find_pairs_brute_force<Disk>(std::span<const Disk>, const Domain&,
                                                             double);
template std::vector<IndexPair> find_pairs_brute_force<Sphere>(std::span<const Sphere>,
                                                               const PipeDomain&, double);

}  // namespace pf::dem
