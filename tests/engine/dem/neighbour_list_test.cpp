// The Verlet list holds every touching pair while the disks move, is rebuilt only when
// they have moved far enough, and the cursor search of the contact history answers as the
// plain search does.
#include "engine/dem/neighbour_list.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "engine/dem/contact_history.hpp"

namespace pf::dem {
namespace {

bool touching(const Disk& a, const Disk& b, const Domain& domain) {
  Eigen::Vector2d d = b.position_m - a.position_m;
  if (domain.periodic_x) d.x() = minimum_image(d.x(), domain.length_m);
  return d.norm() < a.radius_m + b.radius_m;
}

// Reference: the brute-force set of touching pairs (find_pairs_brute_force, skin 0). 400
// disks of 2-6 mm in a 0.2 m x 0.05 m periodic pipe take random steps of up to 0.02 mm
// per coordinate for 300 steps, wrapping across the seam.
TEST(NeighbourList, HoldsEveryTouchingPairWhileTheDisksMove) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Domain domain{0.2, 0.05, true};
  std::vector<Disk> disks;
  for (int k = 0; k < 400; ++k) {
    Disk disk = make_disk(k + 1, 0.002 + 0.004 * unit(rng), 2650.0);
    disk.position_m = {domain.length_m * unit(rng), domain.height_m * unit(rng)};
    disks.push_back(disk);
  }
  NeighbourList list;
  for (int step = 0; step < 300; ++step) {
    for (Disk& disk : disks) {
      disk.position_m += 2e-5 * Eigen::Vector2d(2 * unit(rng) - 1, 2 * unit(rng) - 1);
      disk.position_m.x() = wrap_x(disk.position_m.x(), domain.length_m);
    }
    std::vector<IndexPair> listed_touching;
    for (const IndexPair& p : list.pairs(disks, domain))
      if (touching(disks[p.first], disks[p.second], domain)) listed_touching.push_back(p);
    ASSERT_EQ(listed_touching, find_pairs_brute_force(disks, domain)) << "step " << step;
  }
  // The skin is 0.4 mm (a fifth of the smallest radius); a rebuild is due when the fastest
  // of 400 random walkers (about three times the typical 0.016 sqrt(n) mm after n steps)
  // has gone 0.2 mm: every 15-20 steps. A rebuild every step would mean no reuse.
  EXPECT_GT(list.builds(), 2);
  EXPECT_LT(list.builds(), 100);
}

// Reference: ContactHistory::find(key), the binary search, for every key looked up in
// increasing order (the force loop's), in decreasing order and in random order.
TEST(ContactHistoryCursor, AnswersAsThePlainSearchInAnyOrder) {
  std::vector<ContactHistoryEntry> entries;
  std::vector<ContactKey> queries;
  for (int a = 1; a <= 60; ++a) {
    for (int b : {-4, -1, a + 1, a + 2, a + 7}) {
      queries.push_back({a, b});
      if ((a * 7 + b * 3) % 4 != 0) entries.push_back({{a, b}, 1e-6 * a, 0.0});
    }
  }
  const ContactHistory history(entries);
  std::vector<ContactKey> increasing = queries;
  std::sort(increasing.begin(), increasing.end());
  std::vector<ContactKey> decreasing(increasing.rbegin(), increasing.rend());
  std::vector<ContactKey> shuffled = queries;
  std::shuffle(shuffled.begin(), shuffled.end(), std::mt19937_64(5));
  for (const auto* order : {&increasing, &decreasing, &shuffled}) {
    std::size_t cursor = 0;
    for (const ContactKey& key : *order) EXPECT_EQ(history.find(key, cursor), history.find(key));
  }
}

}  // namespace
}  // namespace pf::dem
