// An open-addressing hash map from non-negative 64-bit keys to ints, cleared in O(1) by bumping
// a generation stamp: the duplicate check of SIPP, which runs thousands of small searches.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace corca::mapf {

class StateMap {
 public:
  void clear() {
    ++generation_;
    size_ = 0;
    if (generation_ == 0) {  // wrapped: old stamps could alias the new generation
      std::fill(stamp_.begin(), stamp_.end(), 0U);
      generation_ = 1;
    }
  }

  // The value stored for key, or nullptr.
  int* find(std::int64_t key) {
    if (stamp_.empty()) return nullptr;
    for (std::size_t i = slot(key);; i = (i + 1) & mask_) {
      if (stamp_[i] != generation_) return nullptr;
      if (keys_[i] == key) return &values_[i];
    }
  }

  // Inserts key with value unless present; returns the stored value either way.
  int& insert(std::int64_t key, int value) {
    if ((size_ + 1) * 2 > stamp_.size()) grow();
    for (std::size_t i = slot(key);; i = (i + 1) & mask_) {
      if (stamp_[i] != generation_) {
        stamp_[i] = generation_;
        keys_[i] = key;
        values_[i] = value;
        ++size_;
        return values_[i];
      }
      if (keys_[i] == key) return values_[i];
    }
  }

 private:
  std::size_t slot(std::int64_t key) const {
    auto h = static_cast<std::uint64_t>(key) * 0x9e3779b97f4a7c15ULL;
    return static_cast<std::size_t>(h >> 20) & mask_;
  }

  void grow() {
    std::vector<std::int64_t> keys = std::move(keys_);
    std::vector<int> values = std::move(values_);
    std::vector<std::uint32_t> stamp = std::move(stamp_);
    const std::size_t capacity = stamp.empty() ? 1024 : stamp.size() * 2;
    keys_.assign(capacity, 0);
    values_.assign(capacity, 0);
    stamp_.assign(capacity, 0U);
    mask_ = capacity - 1;
    const std::uint32_t old = generation_;
    generation_ = 1;
    size_ = 0;
    for (std::size_t i = 0; i < stamp.size(); ++i) {
      if (stamp[i] == old) insert(keys[i], values[i]);
    }
  }

  std::vector<std::int64_t> keys_;
  std::vector<int> values_;
  std::vector<std::uint32_t> stamp_;
  std::size_t mask_ = 0;
  std::size_t size_ = 0;
  std::uint32_t generation_ = 1;
};

}  // namespace corca::mapf
