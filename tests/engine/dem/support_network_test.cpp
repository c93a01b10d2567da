// The deposit's static force network: a cradle's contact forces with friction, and the check
// that keeps a new disk only where every disk it loads can still be held.
#include "engine/dem/support_network.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace pf::dem {
namespace {

Eigen::Vector2d from_vertical(double degrees) {
  const double a = degrees * std::numbers::pi / 180.0;
  return {std::sin(a), std::cos(a)};
}
Eigen::Vector2d tangent(const Eigen::Vector2d& n) { return {-n.y(), n.x()}; }

// Reference: statics of a disk in a symmetric V cradle (normals at +-30 degrees from the
// vertical) under its weight: N = W / (2 cos 30), no friction needed. Tolerance: round-off.
TEST(CradleForces, ASymmetricCradleCarriesTheWeightOnItsNormals) {
  const auto forces = cradle_forces(from_vertical(-30), from_vertical(30), {0.0, 1.0}, 0.0, 0.8);
  ASSERT_TRUE(forces.has_value());
  const double n = 1.0 / (2.0 * std::cos(std::numbers::pi / 6));
  EXPECT_NEAR(forces->first.dot(from_vertical(-30)), n, 1e-15);
  EXPECT_NEAR(forces->second.dot(from_vertical(30)), n, 1e-15);
  EXPECT_NEAR(forces->first.dot(tangent(from_vertical(-30))), 0.0, 1e-15);
}

// Reference: statics of a disk on two contacts without rolling resistance. The torque balance
// makes the two friction forces equal and opposite, so friction widens what a deep cradle
// (normals at +-60 degrees) can hold: a load that needs a support force 70 degrees from the
// vertical is beyond the normals alone but within mu = 0.8. A perch (a support 2 degrees from
// below the centre, the other at 60 degrees on the other side) holds nothing that pushes the
// disk away from its second support at any friction up to 1: the disk rolls over the first
// (at mu >= 2 the two friction forces could hold this one).
TEST(CradleForces, FrictionWidensADeepCradleButHoldsNoPerch) {
  const Eigen::Vector2d deep1 = from_vertical(60), deep2 = from_vertical(-60);
  EXPECT_FALSE(cradle_forces(deep1, deep2, from_vertical(-70), 0.0, 0.0).has_value());
  const auto forces = cradle_forces(deep1, deep2, from_vertical(-70), 0.0, 0.8);
  ASSERT_TRUE(forces.has_value());
  EXPECT_LT((forces->first + forces->second - from_vertical(-70)).norm(), 1e-14);
  const Eigen::Vector2d perch1 = from_vertical(2), perch2 = from_vertical(-60);
  EXPECT_TRUE(cradle_forces(perch1, perch2, from_vertical(-30), 0.0, 0.8).has_value());
  for (const double mu : {0.0, 0.8, 1.0})
    EXPECT_FALSE(cradle_forces(perch1, perch2, from_vertical(10), 0.0, mu).has_value()) << mu;
}

// Reference: the conditions themselves, f_1 + f_2 = S, T_1 + T_2 = m, N_i >= 0 and
// |T_i| <= mu N_i, on random cradles and loads; where none is returned, a scan over the one
// free parameter T_1 finds none either. Tolerance 1e-9 relative (Cramer's rule near parallel
// normals).
TEST(CradleForces, AgreesWithTheConditionsAndAScanOnRandomCradles) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(-85.0, 85.0), unit(-1.0, 1.0);
  const double mu = 0.5;
  int held = 0, refused = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const Eigen::Vector2d n1 = from_vertical(angle(rng)), n2 = from_vertical(angle(rng));
    if (std::abs(n1.x() * n2.y() - n1.y() * n2.x()) < 0.05) continue;
    const Eigen::Vector2d load(unit(rng), 1.0 + unit(rng));
    const double moment = 0.3 * unit(rng);
    const auto forces = cradle_forces(n1, n2, load, moment, mu);
    const auto admissible = [&](double t1) {
      // N from the force balance with T_1 = t1, T_2 = moment - t1.
      const Eigen::Vector2d rhs = load - t1 * tangent(n1) - (moment - t1) * tangent(n2);
      const double det = n1.x() * n2.y() - n1.y() * n2.x();
      const double N1 = (rhs.x() * n2.y() - rhs.y() * n2.x()) / det;
      const double N2 = (n1.x() * rhs.y() - n1.y() * rhs.x()) / det;
      return N1 >= -1e-12 && N2 >= -1e-12 && std::abs(t1) <= mu * N1 + 1e-12 &&
             std::abs(moment - t1) <= mu * N2 + 1e-12;
    };
    if (forces) {
      ++held;
      const double N1 = forces->first.dot(n1), T1 = forces->first.dot(tangent(n1));
      const double N2 = forces->second.dot(n2), T2 = forces->second.dot(tangent(n2));
      EXPECT_LT((forces->first + forces->second - load).norm(), 1e-9);
      EXPECT_NEAR(T1 + T2, moment, 1e-9);
      EXPECT_GE(N1, -1e-12);
      EXPECT_GE(N2, -1e-12);
      EXPECT_LE(std::abs(T1), mu * N1 + 1e-9);
      EXPECT_LE(std::abs(T2), mu * N2 + 1e-9);
    } else {
      ++refused;
      bool found = false;
      for (double t1 = -10.0; t1 <= 10.0 && !found; t1 += 2e-3) found = admissible(t1);
      EXPECT_FALSE(found) << "trial " << trial;
    }
  }
  EXPECT_GT(held, 100);  // 225 and 357 of 600
  EXPECT_GT(refused, 100);
}

// Two floor disks (0, 1) and a third (2) perched nearly on top of disk 0 (2 degrees), leaning
// on disk 1 on its +x side at 60 degrees. A disk landing on disk 2's upper right (75 degrees)
// pushes it toward -x, over disk 0: it does not fit. The same disk landing on its top, a little
// to the left (-10 degrees), presses it into disk 1: it fits.
TEST(SupportNetwork, ADiskThatWouldTipTheDiskBelowItDoesNotFit) {
  SupportNetwork network(0.8);
  network.add_fixed();
  network.add_fixed();
  ASSERT_TRUE(network.fits(0, from_vertical(2), 1, from_vertical(-60), 1.0));
  network.add_cradled(0, from_vertical(2), 1, from_vertical(-60), 1.0);
  EXPECT_FALSE(network.fits(2, from_vertical(75), 1, from_vertical(-30), 1.0));
  EXPECT_TRUE(network.fits(2, from_vertical(-10), 0, from_vertical(40), 1.0));
  // What fits once may not fit again: two such disks tip it where one did not.
  network.add_cradled(2, from_vertical(30), 1, from_vertical(-30), 0.02);
  EXPECT_TRUE(network.fits(2, from_vertical(30), 1, from_vertical(-30), 0.02));
  EXPECT_FALSE(network.fits(2, from_vertical(30), 1, from_vertical(-30), 5.0));
}

}  // namespace
}  // namespace pf::dem
