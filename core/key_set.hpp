// A set of 64-bit keys for hot loops that refill it again and again: open addressing, cleared in
// O(1). Used by the importance estimate (voxels outside the dense mirror) and the TSDF (a frame's
// blocks).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace omtscan {

/// Open-addressing set of 64-bit keys (voxel or block indices), cleared in O(1) by a generation
/// counter: for sets refilled many times (per view, per frame). Not thread-safe.
class KeySet {
 public:
  void clear() {
    if (++gen_ == 0) {
      std::fill(stamp_.begin(), stamp_.end(), 0u);
      gen_ = 1;
    }
    size_ = 0;
  }
  /// True when the key was not in the set.
  bool insert(std::uint64_t key) {
    if (2 * (size_ + 1) > keys_.size()) grow();
    return insert_slot(key);
  }

 private:
  bool insert_slot(std::uint64_t key) {
    const std::size_t mask = keys_.size() - 1;
    std::size_t i = static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ULL) >> 20) & mask;
    while (stamp_[i] == gen_) {
      if (keys_[i] == key) return false;
      i = (i + 1) & mask;
    }
    stamp_[i] = gen_;
    keys_[i] = key;
    ++size_;
    return true;
  }
  void grow() {
    std::vector<std::uint64_t> old_keys = std::move(keys_);
    std::vector<std::uint32_t> old_stamp = std::move(stamp_);
    const std::uint32_t old_gen = gen_;
    const std::size_t n = std::max<std::size_t>(1u << 14, 2 * old_keys.size());
    keys_.assign(n, 0);
    stamp_.assign(n, 0);
    gen_ = 1;
    size_ = 0;
    for (std::size_t i = 0; i < old_keys.size(); ++i)
      if (old_stamp[i] == old_gen) insert_slot(old_keys[i]);
  }
  std::vector<std::uint64_t> keys_;
  std::vector<std::uint32_t> stamp_;
  std::uint32_t gen_ = 1;
  std::size_t size_ = 0;
};

}  // namespace omtscan
