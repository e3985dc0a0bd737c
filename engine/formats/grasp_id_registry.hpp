#pragma once
// Remembers which grasp ids a streamed grasps CSV has finished, in about 8-16 bytes per grasp,
// so that a grasp whose rows are not contiguous is caught without keeping every id in memory.
//
// Only a 64-bit hash of each id is kept. A match is a candidate, not a verdict: the reader
// confirms it by finding the earlier row with that id when it can read its input again (see
// GraspCsvReader), so two ids that merely share a hash are never reported as one.

#include <cstdint>
#include <string_view>
#include <vector>

namespace gwsweep {

class GraspIdRegistry {
 public:
  /// The hash that contains() and add() take (stable within a process; never 0).
  static std::uint64_t hash_of(std::string_view id);

  bool contains(std::uint64_t hash) const;
  /// Records `hash` (a second add of the same hash is a no-op).
  void add(std::uint64_t hash);

  std::size_t size() const { return size_; }

 private:
  std::size_t slot_for(std::uint64_t hash) const { return static_cast<std::size_t>(hash) & mask_; }
  void grow();

  std::vector<std::uint64_t> slots_;  // 0: empty
  std::size_t mask_ = 0;
  std::size_t size_ = 0;
};

}  // namespace gwsweep
