// The large bed: 10^4 disks of the dense-bed scene placed and settled to rest, which
// takes about 10 s of CPU (slow label; the bench's --bed-beads 10000 times it).
#include <gtest/gtest.h>

#include "engine/dem/bed_deposition.hpp"
#include "engine/dem/bed_settling.hpp"
#include "engine/dem/dem_system.hpp"

namespace pf::dem {
namespace {

// Rest criterion of the issue: no disk faster than 1e-6 m/s. Seeds 1-5 rested after 5.0, 3.5,
// 3.5, 6.0 and 5.0 ms of settling (docs/method.md section 10); 20 ms is the cap asked here.
TEST(BedSettlingSlow, TenThousandDisksComeToRestWithinTwentyMilliseconds) {
  DemParameters parameters;
  parameters.domain.length_m = 0.5 * 10000 / 300.0;  // the scene's bed height
  parameters.domain.height_m = 0.1;
  parameters.contact.normal_stiffness_N_m = 7.5e5;
  parameters.contact.tangential_stiffness_N_m = 7.5e5;
  parameters.contact.rolling_model = RollingResistanceModel::elastic_plastic;
  parameters.contact.rolling_friction = 0.1;
  BedDeposit bed;
  bed.count = 10000;
  SettlingOptions options;
  options.max_time_s = 20e-3;
  const SettledBed settled = settle_bed(parameters, deposit_bed(bed, parameters.domain), options);
  EXPECT_TRUE(settled.at_rest) << settled.max_speed_m_s << " m/s after " << settled.settling_time_s
                               << " s";
}

}  // namespace
}  // namespace pf::dem
