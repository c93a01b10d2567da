// The bed-load laws against values worked by hand from the published formulas:
// Meyer-Peter & Mueller 1948 (q* = 8 (theta - 0.047)^1.5) and Wong & Parker 2006
// (q* = 3.97 (theta - 0.0495)^1.5). Tolerance 1e-12 relative: the same arithmetic.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/diag/bed_load_laws.hpp"

namespace pf::diag {
namespace {

TEST(BedLoadLaws, MeyerPeterMuellerAndWongParkerAtTheta01) {
  EXPECT_NEAR(meyer_peter_mueller(0.1), 8.0 * std::pow(0.053, 1.5), 1e-12 * 0.0976);
  EXPECT_NEAR(wong_parker(0.1), 3.97 * std::pow(0.0505, 1.5), 1e-12 * 0.045);
  // Wong & Parker carry about half of MPM's rate at the same theta.
  EXPECT_NEAR(wong_parker(0.1) / meyer_peter_mueller(0.1), 0.4614, 1e-3);
}

TEST(BedLoadLaws, NoTransportBelowTheThreshold) {
  EXPECT_EQ(meyer_peter_mueller(0.047), 0.0);
  EXPECT_EQ(meyer_peter_mueller(0.01), 0.0);
  EXPECT_EQ(wong_parker(0.049), 0.0);
  EXPECT_EQ(wong_parker(-0.2), 0.0);
}

// 8 mm quartz grains (R = 1.65) moving at q_s = 1e-5 m^2/s: sqrt(1.65 * 9.81 * 0.008) = 0.3598 m/s,
// so q* = 1e-5 / (0.3598 * 0.008) = 3.474e-3.
TEST(BedLoadLaws, EinsteinNumberOfQuartzGrains) {
  EXPECT_NEAR(einstein_number(1e-5, 2650, 1000, 9.81, 0.008), 3.474e-3, 1e-6);
}

}  // namespace
}  // namespace pf::diag
