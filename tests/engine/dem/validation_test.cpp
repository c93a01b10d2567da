// Bad parameters and bad initial disks are reported, each with a message that names the fix.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "engine/dem/dem_system.hpp"
#include "engine/dem/dem_validation.hpp"
#include "engine/dem/disk.hpp"
#include "engine/dem/placement.hpp"
#include "engine/perf/fluid_benchmark.hpp"

namespace pf::dem {
namespace {

bool any_contains(const std::vector<std::string>& messages, const std::string& text) {
  for (const std::string& message : messages) {
    if (message.find(text) != std::string::npos) return true;
  }
  return false;
}

std::vector<Disk> good_disks() { return place_row_on_bottom(BedRow{}); }

TEST(Validation, StudyDefaultsAreAccepted) {
  const DemSystem system(DemParameters{}, good_disks());
  EXPECT_TRUE(system.validate().empty());
}

TEST(Validation, BadContactParametersAreReported) {
  const auto problems_with = [](auto change) {
    DemParameters parameters;
    change(parameters.contact);
    return DemSystem(parameters, good_disks()).validate();
  };
  EXPECT_TRUE(any_contains(problems_with([](ContactParameters& c) { c.normal_stiffness_N_m = 0; }),
                           "normal_stiffness_N_m must be positive"));
  EXPECT_TRUE(
      any_contains(problems_with([](ContactParameters& c) { c.tangential_stiffness_N_m = -1e7; }),
                   "tangential_stiffness_N_m must be positive"));
  EXPECT_TRUE(any_contains(problems_with([](ContactParameters& c) { c.restitution = 0.0; }),
                           "restitution must lie in (0, 1]"));
  EXPECT_TRUE(any_contains(problems_with([](ContactParameters& c) { c.restitution = 1.2; }),
                           "restitution must lie in (0, 1]"));
  EXPECT_TRUE(any_contains(problems_with([](ContactParameters& c) { c.friction = -0.1; }),
                           "friction must be >= 0"));
  EXPECT_TRUE(any_contains(problems_with([](ContactParameters& c) {
                             c.rolling_model = RollingResistanceModel::elastic_plastic;
                           }),
                           "rolling_friction is 0"));
  // e = 1 (no dashpot) and mu = 0 (frictionless) are legal limits.
  EXPECT_TRUE(problems_with([](ContactParameters& c) {
                c.restitution = 1.0;
                c.friction = 0.0;
              }).empty());
}

TEST(Validation, OverlappingInitialDisksAreReported) {
  std::vector<Disk> disks = good_disks();
  disks[1].position_m.x() = disks[0].position_m.x() + 1.5 * disks[0].radius_m;
  const std::vector<std::string> problems = DemSystem(DemParameters{}, disks).validate();
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_TRUE(any_contains(problems, "disk 1 (index 0) and disk 2 (index 1) overlap"));
}

TEST(Validation, OverlapAcrossTheSeamIsReported) {
  std::vector<Disk> disks = good_disks();
  disks[0].position_m.x() = 0.001;
  disks[1].position_m.x() = 0.499;
  EXPECT_TRUE(any_contains(DemSystem(DemParameters{}, disks).validate(), "overlap"));
}

// Minimum-image contacts need a period longer than two of the largest disk's diameters (a
// disk of diameter d reaches contact distance d): at L = 2d exactly a disk would touch two
// images of a neighbour; a hair longer is accepted.
TEST(Validation, APeriodShorterThanTwoDiametersIsReported) {
  Disk disk = make_disk(1, 0.006, 2650.0);
  disk.position_m = {0.01, 0.05};
  const std::vector<Disk> one = {disk};
  const auto problems_at = [&](double length_m) {
    DemParameters parameters;
    parameters.domain.length_m = length_m;
    return DemSystem(parameters, one).validate();
  };
  EXPECT_TRUE(
      any_contains(problems_at(0.024), "not longer than two diameters of its largest disk"));
  EXPECT_TRUE(any_contains(problems_at(0.024), "the length must exceed 0.024 m"));
  EXPECT_TRUE(problems_at(0.0241).empty());
  DemParameters closed;
  closed.domain.length_m = 0.02;
  closed.domain.periodic_x = false;  // a closed box has no images
  EXPECT_TRUE(DemSystem(closed, one).validate().empty());
}

TEST(Validation, DisksOutsideThePipeAreReported) {
  std::vector<Disk> disks = good_disks();
  disks[0].position_m.y() = 0.5 * disks[0].radius_m;  // into the bottom wall
  disks[2].position_m.y() = 0.1;                      // centre on the top wall
  disks[4].position_m.x() = 0.7;                      // beyond L
  const std::vector<std::string> problems = DemSystem(DemParameters{}, disks).validate();
  EXPECT_TRUE(any_contains(problems, "disk 1 (index 0) at y = 0.003 m"));
  EXPECT_TRUE(any_contains(problems, "disk 3 (index 2) at y = 0.1 m"));
  EXPECT_TRUE(any_contains(problems, "outside the pipe"));
  EXPECT_TRUE(any_contains(problems, "disk 5 (index 4) at x = 0.7 m is outside the domain"));
  EXPECT_EQ(problems.size(), 3u);
}

TEST(Validation, NonPhysicalDisksAndDuplicateIdsAreReported) {
  std::vector<Disk> disks = good_disks();
  disks[0].mass_kg = 0.0;
  disks[3].id = disks[2].id;
  const std::vector<std::string> problems = DemSystem(DemParameters{}, disks).validate();
  EXPECT_TRUE(any_contains(problems, "mass and inertia must be positive"));
  EXPECT_TRUE(any_contains(problems, "ids must be unique"));
}

// The empirical growth exponent of validate_dem_setup's cost between n and 4n disks: log of the
// time ratio over log 4, each time the best of five runs. A ratio, not a wall-clock bound, so that
// it holds under the sanitizers and on any CPU: O(N) gives about 1, the quadratic pair search 2.
// The calling thread's CPU time, not wall time: on a loaded machine a wall-clock run that lost its
// core for a moment read 1.5 once.
template <typename MakeDisks>
double growth_exponent(int n, MakeDisks make_disks, const DemParameters& parameters) {
  const auto best_seconds = [&](int count) {
    const std::vector<Disk> disks = make_disks(count);
    double best = 1e300;
    for (int repeat = 0; repeat < 5; ++repeat) {
      const double start = perf::thread_cpu_seconds();
      const std::vector<std::string> problems = validate_dem_setup(parameters, disks);
      best = std::min(best, perf::thread_cpu_seconds() - start);
    }
    return best;
  };
  const double small_s = best_seconds(n);
  const double large_s = best_seconds(4 * n);
  std::cout << n << " disks validated in " << small_s << " s, " << 4 * n << " in " << large_s
            << " s\n";
  return std::log(large_s / small_s) / std::log(4.0);
}

// Disks on a square grid, none touching: the overlap search must stay O(N) with the cell list
// (issue 12). Bound 1.5: halfway between linear and quadratic, wide enough for timer noise.
TEST(Validation, ManyDisksAreValidatedInLinearTime) {
  DemParameters parameters;
  parameters.domain.length_m = 1.0;
  parameters.domain.height_m = 1.0;
  const auto grid_of = [](int count) {
    const int side = static_cast<int>(std::lround(std::sqrt(count)));
    const double pitch_m = 1.0 / side;
    std::vector<Disk> disks;
    disks.reserve(static_cast<std::size_t>(side) * side);
    for (int j = 0; j < side; ++j) {
      for (int i = 0; i < side; ++i) {
        Disk disk = make_disk(j * side + i + 1, 0.4 * pitch_m, 2650.0);
        disk.position_m = {(i + 0.5) * pitch_m, (j + 0.5) * pitch_m};
        disks.push_back(disk);
      }
    }
    return disks;
  };
  EXPECT_TRUE(validate_dem_setup(parameters, grid_of(250000)).empty());
  EXPECT_LT(growth_exponent(62500, grid_of, parameters), 1.5);
}

// Disks beyond the end of the pipe are counted after the first few, and are kept out of the
// overlap search (clamped into the last cells they would make it quadratic).
TEST(Validation, ManyMisplacedDisksGiveAScreenfulInLinearTime) {
  const auto misplaced = [](int count) {
    std::vector<Disk> disks;
    for (int k = 0; k < count; ++k) {
      Disk disk = make_disk(k + 1, 0.01, 2650.0);
      disk.position_m = {0.7 + 0.03 * k, 0.01};
      disks.push_back(disk);
    }
    return disks;
  };
  const std::vector<std::string> problems = validate_dem_setup(DemParameters{}, misplaced(100000));
  ASSERT_EQ(problems.size(), kMaxReportedDisks + 1);
  EXPECT_TRUE(any_contains(problems, "and 99990 more problems"));
  EXPECT_LT(growth_exponent(25000, misplaced, DemParameters{}), 1.5);
}

}  // namespace
}  // namespace pf::dem
