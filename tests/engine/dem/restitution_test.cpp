// Restitution of disk-wall and disk-disk collisions against the set coefficient.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/dem/dem_system.hpp"
#include "engine/dem/disk.hpp"
#include "tests/engine/dem/first_contact.hpp"

namespace pf::dem {
namespace {

DemParameters frictionless_dry(double restitution) {
  DemParameters parameters;
  parameters.contact.restitution = restitution;
  parameters.contact.friction = 0.0;
  parameters.fluid_density_kg_m3 = 0.0;  // no fluid: plain weight
  return parameters;
}

// Drop from drop_m above the wall; returns v_out / v_in of the first bounce, measured on the
// last substep before the contact and the first after it.
double wall_rebound_ratio(const DemParameters& parameters, double drop_m = 0.02) {
  Disk disk = make_disk(1, 0.005, 2650.0);
  disk.position_m = {0.25, 0.005 + drop_m};
  DemSystem system(parameters, {disk});
  return first_rebound_ratio(
      system, [](const DemSystem& s) { return s.disks()[0].velocity_m_s.y(); }, 10'000'000);
}

// Reference: the set restitution e (the dashpot is calibrated on the clamped contact,
// Schwager & Poeschel 2007). Tolerance 2% of e (issue 3), at the default time step. Gravity
// acts during the ~10 us contact but changes v by < 1e-4 m/s of the ~0.5 m/s impact. Twelve
// drop heights 13.7 um apart put the contact onset at different phases within a substep,
// which is where a first-order error would show.
class WallRestitution : public ::testing::TestWithParam<double> {};

TEST_P(WallRestitution, ReboundMatchesSetCoefficient) {
  const double e = GetParam();
  check_restitution_over_phases(
      e, 12, [e](int k) { return wall_rebound_ratio(frictionless_dry(e), 0.01 + 13.7e-6 * k); },
      "disk-wall");
}

// Two equal disks head-on at +-0.5 m/s, no gravity: e = -(v2' - v1') / (v2 - v1).
// Same reference and tolerance; eight initial gaps vary the onset phase.
double head_on_restitution(double e, double gap_m) {
  DemParameters parameters = frictionless_dry(e);
  parameters.gravity_m_s2.setZero();
  Disk left = make_disk(1, 0.005, 2650.0);
  Disk right = make_disk(2, 0.005, 2650.0);
  left.position_m = {0.2, 0.05};
  right.position_m = {0.2 + 0.01 + gap_m, 0.05};
  left.velocity_m_s = {0.5, 0.0};
  right.velocity_m_s = {-0.5, 0.0};
  DemSystem system(parameters, {left, right});
  // The relative velocity's rebound: -(v2' - v1') / (v2 - v1), with v2 - v1 = -1 m/s.
  const double measured = first_rebound_ratio(
      system,
      [](const DemSystem& s) {
        return s.disks()[1].velocity_m_s.x() - s.disks()[0].velocity_m_s.x();
      },
      1'000'000);
  // Momentum is exchanged in equal and opposite amounts (Newton's third law), to rounding.
  EXPECT_NEAR(system.disks()[0].velocity_m_s.x() + system.disks()[1].velocity_m_s.x(), 0.0, 1e-12);
  return measured;
}

TEST_P(WallRestitution, HeadOnPairMatchesSetCoefficient) {
  const double e = GetParam();
  check_restitution_over_phases(
      e, 8, [e](int k) { return head_on_restitution(e, 1e-4 + 3.1e-8 * k); }, "disk-disk");
}

INSTANTIATE_TEST_SUITE_P(Coefficients, WallRestitution, ::testing::Values(0.3, 0.6, 0.9));

// Why the substep is 1/20 of the contact period (bench/README.md): the worst
// restitution error of a disk striking a wall over twelve onset phases, at
// 1/20 and at 1/10, for the three coefficients (the disk-disk contact has the
// same stiffest mode per effective mass). Only 1/20 must hold the 2% bound.
TEST(SubstepLength, RestitutionErrorAtATwentiethAndATenthOfTheContactPeriod) {
  for (const double fraction : {1.0 / 20, 1.0 / 10}) {
    for (const double e : {0.3, 0.6, 0.9}) {
      DemParameters parameters = frictionless_dry(e);
      parameters.time_step_fraction = fraction;
      double worst = 0.0;
      for (int k = 0; k < 12; ++k)
        worst =
            std::max(worst, std::abs(wall_rebound_ratio(parameters, 0.01 + 13.7e-6 * k) / e - 1.0));
      std::printf("substep 1/%.0f of the contact period, e = %.1f: worst disk-wall error %.2f%%\n",
                  1.0 / fraction, e, 100.0 * worst);
      if (fraction == 1.0 / 20) {
        EXPECT_LT(worst, 0.02);
      }
    }
  }
}

// The study's log-decrement dashpot with the clamp rebounds harder than its nominal e: the
// measured value must match the clamped-contact prediction (Schwager & Poeschel 2007) within 2%,
// e.g. 0.632 for nominal 0.6 and 0.397 for 0.3.
TEST(LogDecrementDashpot, ReboundsAsTheClampedContactPredicts) {
  for (const double e : {0.3, 0.6, 0.9}) {
    DemParameters parameters = frictionless_dry(e);
    parameters.contact.dashpot = DashpotCalibration::log_decrement;
    const double predicted = clamped_restitution(log_decrement_damping_ratio(e));
    const double measured = wall_rebound_ratio(parameters);
    std::printf("log-decrement e = %.2f: clamped prediction %.4f, measured %.4f\n", e, predicted,
                measured);
    EXPECT_NEAR(measured, predicted, 0.02 * predicted);
  }
}

}  // namespace
}  // namespace pf::dem
