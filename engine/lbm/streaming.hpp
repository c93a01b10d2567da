// Pull streaming of one cell: periodic in x; in y either half-way bounce-back
// walls below y = 0 and above y = ny - 1 (the pipe, docs/method.md section 3) or
// periodic (a box without walls, for verification).
#pragma once

#include <cstddef>

#include "engine/lbm/lbm_field.hpp"

namespace pf::lbm {

// kWalls: half-way bounce-back, no slip. kSlipWalls: specular reflection, so
// the wall itself carries no shear stress; a wall model then applies the wall
// stress as a force on the first row (docs/method.md section 3).
enum class BoundaryY { kWalls, kPeriodic, kSlipWalls };

inline bool has_walls(BoundaryY boundary) { return boundary != BoundaryY::kPeriodic; }

// How the kernel moves populations between cells (docs/method.md section 3,
// "Streaming"): kPull gathers from one lattice into a second; kAa (Bailey et
// al. 2009) alternates, in one lattice, a local pass that collides each cell
// in its own slots with a neighbour pass that reads from and writes back to
// the slots the pull kernel would read. Both give the same numbers.
enum class StreamingScheme { kPull, kAa };

inline int wrap(int i, int n) { return i < 0 ? i + n : (i >= n ? i - n : i); }

// Where in the post-collision field the population arriving at (x, y) in
// direction i comes from. A population whose source lies inside a wall is one
// that left the first row towards the wall half a cell outside it: under
// bounce-back the one that left (x, y) in the opposite direction, under
// specular reflection the one that left (x - c_x, y) in the mirrored direction.
struct PullSource {
  int direction;
  int x, y;
};

inline PullSource pull_source(int nx, int ny, BoundaryY boundary, int i, int x, int y) {
  const int sy = y - kCy[i];
  const bool from_wall = (sy < 0 || sy >= ny) && has_walls(boundary);
  if (from_wall && boundary == BoundaryY::kWalls) return {kOpposite[i], x, y};
  if (from_wall) return {kMirrorY[i], wrap(x - kCx[i], nx), y};
  return {i, wrap(x - kCx[i], nx), wrap(sy, ny)};
}

// The index in LbmField::raw() of that source.
template <class Real>
inline std::size_t pull_source_slot(const BasicLbmField<Real>& field, BoundaryY boundary, int i,
                                    int x, int y) {
  const PullSource s = pull_source(field.nx(), field.ny(), boundary, i, x, y);
  return s.direction * field.cells() + field.index(s.x, s.y);
}

// Gathers the populations arriving at (x, y) from the post-collision field.
inline void gather_cell(const LbmField& post, BoundaryY boundary, int x, int y,
                        double (&f)[kQ]) {
  for (int i = 0; i < kQ; ++i) f[i] = post.raw()[pull_source_slot(post, boundary, i, x, y)];
}

}  // namespace pf::lbm
