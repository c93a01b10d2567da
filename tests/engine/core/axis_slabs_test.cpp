// The split of the 3D pipe's axis over ranks (engine/core/axis_slabs.hpp): the
// slabs tile the planes in rank order and differ by at most one plane; more
// ranks than planes is refused; on one rank the per-plane totals are the sums
// in plane order (exact here: small integers).
#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "engine/core/axis_slabs.hpp"

namespace pf {
namespace {

TEST(AxisSlabs, SlabsTileTheAxisInRankOrder) {
  for (int ranks : {1, 2, 3, 4, 7}) {
    int next = 0;
    for (int r = 0; r < ranks; ++r) {
      const AxisSlab s = axis_slab(23, r, ranks);
      EXPECT_EQ(s.first, next);
      EXPECT_GE(s.planes, 23 / ranks);
      EXPECT_LE(s.planes, 23 / ranks + 1);
      EXPECT_EQ(s.global_planes, 23);
      next += s.planes;
    }
    EXPECT_EQ(next, 23);
  }
}

TEST(AxisSlabs, MoreRanksThanPlanesIsRefused) {
  EXPECT_THROW(axis_slab(3, 0, 4), std::invalid_argument);
}

TEST(AxisSlabs, SingleRankTotalsSumAndTakeTheLargest) {
  const AxisSlab slab = axis_slab(3, 0, 1);
  const std::vector<double> planes = {1, 5, 2, 7, 3, 6};  // 3 planes x (sum, max)
  const bool maximum[2] = {false, true};
  const std::vector<double> t = axis_totals(single_rank(), slab, planes, 2, maximum);
  EXPECT_EQ(t[0], 6.0);
  EXPECT_EQ(t[1], 7.0);
}

}  // namespace
}  // namespace pf
