// Settling a deposited bed to rest, and the local damping that speeds it up.
#include "engine/dem/bed_settling.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "engine/dem/bed_deposition.hpp"
#include "engine/dem/cell_list.hpp"
#include "engine/dem/dem_system.hpp"

namespace pf::dem {
namespace {

DemParameters bed_parameters(double length_m) {
  DemParameters parameters;
  parameters.domain.length_m = length_m;
  parameters.domain.height_m = 0.1;
  // Rolling resistance as in scenes/dense-bed.yaml: without it frictional disk piles creep by
  // rolling (docs/method.md section 10).
  parameters.contact.rolling_model = RollingResistanceModel::elastic_plastic;
  parameters.contact.rolling_friction = 0.1;
  return parameters;
}

std::vector<Disk> study_deposit(int count, const Domain& domain) {
  BedDeposit bed;  // 6-10 mm uniform: the dense-bed scene's sizes
  bed.count = count;
  return deposit_bed(bed, domain);
}

double worst_overlap_fraction(const std::vector<Disk>& disks, const Domain& domain) {
  double worst = 0.0;
  for (const IndexPair& pair : find_pairs_brute_force(disks, domain)) {
    const Disk& a = disks[pair.first];
    const Disk& b = disks[pair.second];
    Eigen::Vector2d sep = b.position_m - a.position_m;
    sep.x() = minimum_image(sep.x(), domain.length_m);
    worst = std::max(
        worst, (a.radius_m + b.radius_m - sep.norm()) / (2.0 * std::min(a.radius_m, b.radius_m)));
  }
  return worst;
}

// Reference: Cundall's local damping takes alpha |F| off a force against the motion, so a disk
// falling freely under its submerged weight accelerates at (1 - alpha) g' exactly (g' the
// buoyancy-reduced gravity); velocity Verlet integrates a constant acceleration without error.
// Tolerance 1e-12 relative: round-off over 1000 substeps.
TEST(LocalDamping, AFreelyFallingDiskAcceleratesAtOneMinusAlphaOfItsWeight) {
  DemParameters parameters = bed_parameters(0.2);
  Disk disk;
  disk.radius_m = 0.004;
  disk.mass_kg = 2650 * 3.14159265358979 * disk.radius_m * disk.radius_m * 1e-3;
  disk.inertia_kg_m2 = 0.5 * disk.mass_kg * disk.radius_m * disk.radius_m;
  disk.position_m = {0.1, 0.05};
  disk.velocity_m_s = {0.0, -1e-3};  // already moving: sgn(v) decides the damping's sign
  DemSystem dem(parameters, {disk});
  const double alpha = 0.3;
  dem.set_local_damping(alpha);
  const double dt = 1e-5;
  for (int k = 0; k < 1000; ++k) dem.step(dt);
  const Disk& d = dem.disks()[0];
  const double g_submerged = dem.submerged_weight_N(d).y() / d.mass_kg;
  const double expected = -1e-3 + (1.0 - alpha) * g_submerged * 1000 * dt;
  EXPECT_NEAR(d.velocity_m_s.y(), expected, 1e-12 * std::abs(expected));
  EXPECT_EQ(d.velocity_m_s.x(), 0.0);
}

TEST(LocalDamping, ZeroIsTheUndampedIntegratorBitForBit) {
  const DemParameters parameters = bed_parameters(0.2);
  const std::vector<Disk> deposit = study_deposit(60, parameters.domain);
  DemSystem plain(parameters, deposit), zero(parameters, deposit);
  zero.set_local_damping(0.0);
  for (int k = 0; k < 20; ++k) {
    plain.advance(1e-4);
    zero.advance(1e-4);
  }
  for (std::size_t i = 0; i < deposit.size(); ++i) {
    EXPECT_EQ(plain.disks()[i].position_m, zero.disks()[i].position_m) << i;
    EXPECT_EQ(plain.disks()[i].velocity_m_s, zero.disks()[i].velocity_m_s) << i;
    EXPECT_EQ(plain.disks()[i].omega_rad_s, zero.disks()[i].omega_rad_s) << i;
  }
  EXPECT_THROW(zero.set_local_damping(1.0), std::invalid_argument);
  EXPECT_THROW(zero.set_local_damping(-0.1), std::invalid_argument);
}

// The rest criterion: after settling under buoyant weight, no disk moves faster than
// 1e-6 m/s and no pair overlaps by more than 1% of a diameter. A damped settling must leave a
// bed that an undamped DEM keeps at rest: 20 ms on (about 40 contact periods at the default
// stiffness), no disk reaches 1e-5 m/s.
TEST(BedSettling, TheDepositedBedComesToRestAndStaysThereUndamped) {
  const DemParameters parameters = bed_parameters(0.2);
  const SettledBed settled = settle_bed(parameters, study_deposit(150, parameters.domain));
  EXPECT_TRUE(settled.at_rest) << "max speed " << settled.max_speed_m_s << " after "
                               << settled.settling_time_s << " s";
  EXPECT_LT(settled.max_speed_m_s, 1e-6);
  EXPECT_LT(worst_overlap_fraction(settled.disks, parameters.domain), 0.01);
  EXPECT_FALSE(settled.history.empty());
  DemSystem undamped = DemSystem::restore(parameters, settled.disks, settled.history, 0.0);
  double fastest = 0.0;
  for (int k = 0; k < 200; ++k) {
    undamped.advance(1e-4);
    fastest = std::max(fastest, max_disk_speed_m_s(undamped.disks()));
  }
  EXPECT_LT(fastest, 1e-5);
}

// The reason for the damping: the contact dashpots alone take the pile's slow collective modes
// out slowly. The docs/method.md section 10 table measured 11x to 18x for 300 beads; a third is
// asked for here.
TEST(BedSettling, LocalDampingSettlesTheBedFasterThanTheDashpotsAlone) {
  const DemParameters parameters = bed_parameters(0.2);
  const std::vector<Disk> deposit = study_deposit(150, parameters.domain);
  SettlingOptions dashpots_only;
  dashpots_only.local_damping = 0.0;
  const SettledBed undamped = settle_bed(parameters, deposit, dashpots_only);
  const SettledBed damped = settle_bed(parameters, deposit);
  ASSERT_TRUE(undamped.at_rest);
  ASSERT_TRUE(damped.at_rest);
  EXPECT_LT(damped.settling_time_s, undamped.settling_time_s / 3.0)
      << "damped " << damped.settling_time_s << " s, undamped " << undamped.settling_time_s << " s";
}

// The dense-bed scene's contacts (scenes/dense-bed.yaml: k = 7.5e5 N/m, EPSD mu_r = 0.1).
DemParameters scene_parameters(double length_m) {
  DemParameters parameters = bed_parameters(length_m);
  parameters.contact.normal_stiffness_N_m = 7.5e5;
  parameters.contact.tangential_stiffness_N_m = 7.5e5;
  return parameters;
}

// The deposit's network check (support_network.hpp) is what lets every bed rest in a few ms:
// the 300-bead scene's bed comes to rest within 5 ms of settling (1.5-3 ms measured for ten
// seeds each way, docs/method.md section 10; six and four here, for the sanitizer pass's time)
// in the periodic pipe and between closed ends (where redrawn disks that could rest against an
// end wall unchecked once grew a column there until the bed no longer fitted: seed 4), whereas
// the deposit checked disk by disk left seed 5 with a leaning column that rolled for 0.19 s:
// unchecked, it still moves at 7e-5 m/s after 10 ms.
TEST(BedSettling, EverySeedOfTheSceneBedRestsWithinMilliseconds) {
  SettlingOptions options;
  options.max_time_s = 5e-3;
  for (const bool periodic : {true, false}) {
    DemParameters parameters = scene_parameters(0.5);
    parameters.domain.periodic_x = periodic;
    for (std::uint64_t seed = 1; seed <= (periodic ? 6u : 4u); ++seed) {
      BedDeposit bed;
      bed.count = 300;
      bed.seed = seed;
      const SettledBed settled =
          settle_bed(parameters, deposit_bed(bed, parameters.domain), options);
      EXPECT_TRUE(settled.at_rest) << "periodic " << periodic << ", seed " << seed << ": "
                                   << settled.max_speed_m_s << " m/s after "
                                   << settled.settling_time_s << " s";
    }
  }
  const DemParameters parameters = scene_parameters(0.5);
  BedDeposit unchecked;
  unchecked.count = 300;
  unchecked.seed = 5;
  unchecked.stable_network = false;
  options.max_time_s = 10e-3;
  EXPECT_FALSE(settle_bed(parameters, deposit_bed(unchecked, parameters.domain), options).at_rest);
}

}  // namespace
}  // namespace pf::dem
