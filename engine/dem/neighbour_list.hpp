// NeighbourList: the disk pairs that can touch, kept between substeps (a Verlet list over
// the cell grid, Verlet 1967; Allen & Tildesley, Computer Simulation of Liquids, 5.3).
#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

#include "engine/dem/cell_list.hpp"
#include "engine/dem/disk.hpp"
#include "engine/dem/domain.hpp"

namespace pf::dem {

class NeighbourList {
 public:
  // skin = skin_radii x the smallest radius.
  explicit NeighbourList(double skin_radii = 0.2) : skin_radii_(skin_radii) {}

  // Pairs (first < second, sorted) whose centres were within r_i + r_j + skin when the list
  // was built. It is rebuilt from the cell grid once some disk has moved more than skin / 2
  // since then, so every pair that overlaps now is in it: two disks further apart than
  // r_i + r_j + skin, each moved by at most skin / 2, cannot touch.
  const std::vector<IndexPair>& pairs(std::span<const Disk> disks, const Domain& domain);

  long builds() const { return builds_; }

 private:
  bool needs_build(std::span<const Disk> disks, const Domain& domain) const;

  double skin_radii_;
  double skin_m_ = 0;
  CellList cells_;
  std::vector<IndexPair> pairs_;
  std::vector<Eigen::Vector2d> built_at_m_;  // the positions at the last build
  long builds_ = 0;
};

}  // namespace pf::dem
