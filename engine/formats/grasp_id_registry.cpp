#include "engine/formats/grasp_id_registry.hpp"

#include <functional>

namespace gwsweep {
namespace {

// Open addressing with linear probing, at most three quarters full: between 8 and 16 bytes of
// table per grasp (16 MB for a million grasps) and short probe sequences.
constexpr std::size_t kInitialSlots = 1024;

// Mixes the library's string hash once more (a 64-bit finaliser), so that the low bits that pick
// the slot depend on every bit, whatever the standard library's hash looks like.
std::uint64_t mix(std::uint64_t h) {
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdULL;
  h ^= h >> 33;
  h *= 0xc4ceb9fe1a85ec53ULL;
  h ^= h >> 33;
  return h;
}

}  // namespace

std::uint64_t GraspIdRegistry::hash_of(std::string_view id) {
  const std::uint64_t h = mix(static_cast<std::uint64_t>(std::hash<std::string_view>{}(id)));
  return h == 0 ? 1 : h;  // 0 marks an empty slot
}

bool GraspIdRegistry::contains(std::uint64_t hash) const {
  if (slots_.empty()) return false;
  for (std::size_t i = slot_for(hash);; i = (i + 1) & mask_) {
    if (slots_[i] == hash) return true;
    if (slots_[i] == 0) return false;
  }
}

void GraspIdRegistry::add(std::uint64_t hash) {
  if (4 * (size_ + 1) > 3 * slots_.size()) grow();
  std::size_t i = slot_for(hash);
  while (slots_[i] != 0) {
    if (slots_[i] == hash) return;
    i = (i + 1) & mask_;
  }
  slots_[i] = hash;
  ++size_;
}

void GraspIdRegistry::grow() {
  std::vector<std::uint64_t> old = std::move(slots_);
  slots_.assign(old.empty() ? kInitialSlots : 2 * old.size(), 0);
  mask_ = slots_.size() - 1;
  for (const std::uint64_t hash : old) {
    if (hash == 0) continue;
    std::size_t i = slot_for(hash);
    while (slots_[i] != 0) i = (i + 1) & mask_;
    slots_[i] = hash;
  }
}

}  // namespace gwsweep
