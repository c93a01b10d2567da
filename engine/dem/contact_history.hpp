// Per-contact spring history (tangential and rolling springs), keyed by sorted disk ids.
#pragma once

#include <compare>
#include <span>
#include <vector>

namespace pf::dem {

// Wall "ids" used as the second key of a disk-wall contact; disk ids must be >= 0.
inline constexpr int kBottomWallId = -1;
inline constexpr int kTopWallId = -2;
inline constexpr int kLeftWallId = -3;   // x = 0, only in a closed box
inline constexpr int kRightWallId = -4;  // x = L, only in a closed box

// A disk pair is (smaller id, larger id); a disk-wall pair is (disk id, wall id).
struct ContactKey {
  int first_id = 0;
  int second_id = 0;
  auto operator<=>(const ContactKey&) const = default;
};

ContactKey disk_pair_key(int id_a, int id_b);

// Plain data so that a checkpoint can store it and restore it bit for bit.
struct ContactHistoryEntry {
  ContactKey key;
  double tangential_spring_m = 0.0;  // xi: relative tangential displacement of the second body
  double rolling_spring_torque_N_m = 0.0;  // EPSD state (0 for the other rolling models)
  auto operator<=>(const ContactHistoryEntry&) const = default;
};

// Entries sorted by key, unique. A contact keeps its entry while it overlaps; a step stores
// only the contacts it found, so a pair that separates loses its history.
class ContactHistory {
 public:
  ContactHistory() = default;
  // Throws std::invalid_argument if the keys repeat; sorts them otherwise.
  explicit ContactHistory(std::vector<ContactHistoryEntry> entries);

  // The entry for key, or nullptr for a new contact (binary search over the sorted entries).
  const ContactHistoryEntry* find(const ContactKey& key) const;
  // The same, searching from `cursor` (a position in entries(), left where key is or would
  // be): O(1) for keys looked up in increasing order, as the force loop looks them up; any
  // other order is still answered correctly.
  const ContactHistoryEntry* find(const ContactKey& key, std::size_t& cursor) const;
  std::span<const ContactHistoryEntry> entries() const { return entries_; }
  std::size_t size() const { return entries_.size(); }

  // Replace everything by the contacts of a new step (any order; sorted here).
  void replace(std::vector<ContactHistoryEntry>&& entries);
  // The same, handing the old storage back in `entries` for the next step to reuse.
  void exchange(std::vector<ContactHistoryEntry>& entries);

 private:
  std::vector<ContactHistoryEntry> entries_;
};

}  // namespace pf::dem
