// The deposited bed: every disk rests on the floor, against an end wall or cradled between two
// disks below it, and nothing overlaps (its settling: bed_settling_test.cpp).
#include "engine/dem/bed_deposition.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "engine/dem/cell_list.hpp"
#include "engine/dem/dem_system.hpp"
#include "engine/dem/dem_validation.hpp"
#include "engine/diag/bed_structure.hpp"

namespace pf::dem {
namespace {

Domain pipe(double length_m = 0.4, double height_m = 0.1) {
  Domain domain;
  domain.length_m = length_m;
  domain.height_m = height_m;
  return domain;
}

BedDeposit study_bed(int count) {
  BedDeposit bed;  // 6-10 mm uniform: the dense-bed scene's sizes
  bed.count = count;
  return bed;
}

// Reference: static stability of a disk under gravity with frictionless contacts -- it rests
// on the floor, or two of its contacts (disks or an end wall) carry its weight with both normal
// forces pushing: N1 n1 + N2 n2 = up with N1, N2 >= 0 (Visscher & Bolsterli 1972). Counts the
// disks that are held neither way.
int unsupported_disks(const std::vector<Disk>& disks, const Domain& domain) {
  const double tolerance = 1e-9;
  int unsupported = 0;
  for (std::size_t i = 0; i < disks.size(); ++i) {
    const Disk& d = disks[i];
    if (std::abs(d.position_m.y() - d.radius_m) < tolerance) continue;
    std::vector<Eigen::Vector2d> normals;  // from each contact into the disk
    if (!domain.periodic_x && std::abs(d.position_m.x() - d.radius_m) < tolerance)
      normals.emplace_back(1.0, 0.0);
    if (!domain.periodic_x && std::abs(domain.length_m - d.radius_m - d.position_m.x()) < tolerance)
      normals.emplace_back(-1.0, 0.0);
    for (std::size_t j = 0; j < disks.size(); ++j) {
      if (j == i) continue;
      Eigen::Vector2d sep = d.position_m - disks[j].position_m;
      if (domain.periodic_x) sep.x() = minimum_image(sep.x(), domain.length_m);
      if (std::abs(sep.norm() - d.radius_m - disks[j].radius_m) < tolerance)
        normals.push_back(sep.normalized());
    }
    bool held = false;
    for (std::size_t a = 0; a < normals.size() && !held; ++a) {
      for (std::size_t b = a + 1; b < normals.size() && !held; ++b) {
        const Eigen::Vector2d& n1 = normals[a];
        const Eigen::Vector2d& n2 = normals[b];
        const double det = n1.x() * n2.y() - n1.y() * n2.x();
        held = std::abs(det) > 1e-12 && -n2.x() / det >= 0.0 && n1.x() / det >= 0.0;
      }
    }
    if (!held) ++unsupported;
  }
  return unsupported;
}

TEST(BedDeposition, EveryDiskIsHeldByTheFloorOrTwoSupportsAndNoneOverlap) {
  for (const bool periodic : {true, false}) {
    Domain domain = pipe();
    domain.periodic_x = periodic;
    const std::vector<Disk> disks = deposit_bed(study_bed(300), domain);
    ASSERT_EQ(disks.size(), 300u);
    DemParameters parameters;
    parameters.domain = domain;
    // Touching to round-off: validation allows 1e-6 r of overlap.
    EXPECT_TRUE(validate_dem_setup(parameters, disks).empty()) << "periodic " << periodic;
    // Wedges (bed_deposition.cpp) may leave a rare disk held by friction only: at most 1%.
    EXPECT_LE(unsupported_disks(disks, domain), 3) << "periodic " << periodic;
    for (std::size_t i = 0; i < disks.size(); ++i) {
      EXPECT_GE(disks[i].radius_m, 0.003 - 1e-15);
      EXPECT_LE(disks[i].radius_m, 0.005 + 1e-15);
      if (!periodic) {
        EXPECT_GE(disks[i].position_m.x(), disks[i].radius_m - 1e-12);
        EXPECT_LE(disks[i].position_m.x(), domain.length_m - disks[i].radius_m + 1e-12);
      }
    }
  }
}

TEST(BedDeposition, IsDeterministicForASeed) {
  const std::vector<Disk> a = deposit_bed(study_bed(100), pipe());
  const std::vector<Disk> b = deposit_bed(study_bed(100), pipe());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].position_m, b[i].position_m);
  BedDeposit other = study_bed(100);
  other.seed = 2;
  EXPECT_NE(deposit_bed(other, pipe())[50].position_m, a[50].position_m);
}

// Reference: random sequential deposition of disks with rolling packs at an area fraction of
// about 0.8 (Visscher & Bolsterli 1972 report 0.82 for equal disks): porosity 0.1-0.3 for a
// 6-10 mm mixture, taken over the bed below its surface, floor layer included.
TEST(BedDeposition, PorosityIsThatOfARandomDiskPacking) {
  const Domain domain = pipe(0.5);
  const std::vector<Disk> disks = deposit_bed(study_bed(400), domain);
  const diag::BedStructure bed = diag::bed_structure(disks, domain.length_m, domain.height_m, 0.0005);
  EXPECT_GT(bed.porosity, 0.10);
  EXPECT_LT(bed.porosity, 0.30);
  // 400 disks of mean area pi E[d^2] / 4 = 51.3 mm^2 (uniform d in 6-10 mm: E[d^2] =
  // 65.3 mm^2) cover 0.0205 m^2: at porosity 0.1-0.3 in a 0.5 m pipe they stand 4.6-5.9 cm high.
  EXPECT_GT(bed.surface_height_m, 0.044);
  EXPECT_LT(bed.surface_height_m, 0.062);
}

TEST(BedDeposition, FillsToAHeightOrASolidFraction) {
  const Domain domain = pipe();
  BedDeposit fill;
  fill.bed_height_m = 0.03;
  const std::vector<Disk> filled = deposit_bed(fill, domain);
  double highest = 0.0;
  for (const Disk& d : filled) highest = std::max(highest, d.position_m.y() + d.radius_m);
  EXPECT_LE(highest, 0.03);
  EXPECT_GT(highest, 0.03 - 0.010);  // within one largest diameter of the height
  const diag::BedStructure bed = diag::bed_structure(filled, domain.length_m, domain.height_m, 0.0005);
  EXPECT_GT(bed.surface_height_m, 0.03 - 0.010);

  BedDeposit fraction;
  fraction.solid_fraction = 0.2;
  const std::vector<Disk> drawn = deposit_bed(fraction, domain);
  double area = 0.0;
  for (const Disk& d : drawn) area += std::numbers::pi * d.radius_m * d.radius_m;
  const double target = 0.2 * domain.length_m * domain.height_m;
  EXPECT_GE(area, target);
  EXPECT_LT(area, target + std::numbers::pi * 0.005 * 0.005);  // at most one disk over
}

// Reference: the median of a log-normal distribution is exp(mu); truncation to a symmetric
// band in ln d keeps it. Tolerance 3%: the sample median of 2000 draws with sigma = ln 1.2 has a
// standard error of about 1.25 sigma / sqrt(2000) = 0.5%.
TEST(BedDeposition, LogNormalSizesKeepTheirMedianInsideTheBand) {
  BedDeposit bed;
  bed.count = 2000;
  bed.sizes.distribution = SizeDistribution::kLogNormal;
  bed.sizes.min_diameter_m = 0.008 / 1.44;
  bed.sizes.max_diameter_m = 0.008 * 1.44;
  const std::vector<Disk> disks = deposit_bed(bed, pipe(2.0));
  std::vector<double> d;
  for (const Disk& disk : disks) d.push_back(2.0 * disk.radius_m);
  std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
  EXPECT_NEAR(d[d.size() / 2], 0.008, 0.03 * 0.008);
  EXPECT_GE(*std::min_element(d.begin(), d.end()), bed.sizes.min_diameter_m);
  EXPECT_LE(*std::max_element(d.begin(), d.end()), bed.sizes.max_diameter_m);
}

TEST(BedDeposition, ABedTooHighForThePipeIsRefusedInOneLine) {
  try {
    deposit_bed(study_bed(2000), pipe(0.2));
    FAIL() << "expected a refusal";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("does not fit"), std::string::npos) << e.what();
  }
}

// Ten thousand disks: placement stays near O(N) (columns), and the result is valid.
TEST(BedDeposition, TenThousandDisksArePlacedAndValid) {
  const Domain domain = pipe(12.0);  // a bed about 6 cm high
  const std::vector<Disk> disks = deposit_bed(study_bed(10000), domain);
  ASSERT_EQ(disks.size(), 10000u);
  DemParameters parameters;
  parameters.domain = domain;
  EXPECT_TRUE(validate_dem_setup(parameters, disks).empty());
}

}  // namespace
}  // namespace pf::dem
