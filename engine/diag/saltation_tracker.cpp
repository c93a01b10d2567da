// Saltation bookkeeping (see saltation_tracker.hpp).
#include "engine/diag/saltation_tracker.hpp"

#include <algorithm>

namespace pf::diag {

SaltationTracker::SaltationTracker(double threshold_diameters)
    : threshold_diameters_(threshold_diameters) {}

void SaltationTracker::update(std::span<const dem::Disk> disks, double time_s) {
  if (records_.size() != disks.size()) {
    records_.assign(disks.size(), SaltationRecord{});
    for (std::size_t k = 0; k < disks.size(); ++k) records_[k].id = disks[k].id;
    count_ = 0;
  }
  for (std::size_t k = 0; k < disks.size(); ++k) {
    const dem::Disk& d = disks[k];
    SaltationRecord& r = records_[k];
    const double lift = lift_m(d);
    r.max_lift_m = std::max(r.max_lift_m, lift);
    if (!r.saltated && saltating_now(d)) {
      r.saltated = true;
      r.order = ++count_;
      r.first_saltation_time_s = time_s;
    }
  }
}

bool SaltationTracker::saltating_now(const dem::Disk& d) const {
  return lift_m(d) - base_height_m_ > threshold_diameters_ * 2.0 * d.radius_m;
}

void SaltationTracker::restore(std::vector<SaltationRecord> records) {
  records_ = std::move(records);
  count_ = static_cast<int>(std::count_if(records_.begin(), records_.end(),
                                          [](const SaltationRecord& r) { return r.saltated; }));
}

}  // namespace pf::diag
