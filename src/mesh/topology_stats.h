// Internals of compute_stats (include/boundlod/stats.h), exposed for tests.
#pragma once

#include <cstdint>
#include <numeric>
#include <vector>

#include "boundlod/stats.h"

namespace boundlod::detail {

// An undirected edge as one 64-bit key: smaller index in the high half.
inline uint64_t edge_key(uint32_t a, uint32_t b) {
  return a < b ? (uint64_t{a} << 32) | b : (uint64_t{b} << 32) | a;
}

// Union–find with path halving and union by size.
class DisjointSets {
 public:
  explicit DisjointSets(std::size_t n) : parent_(n), size_(n, 1) { std::iota(parent_.begin(), parent_.end(), 0u); }
  uint32_t find(uint32_t x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  // Returns the new root.
  uint32_t unite(uint32_t a, uint32_t b) {
    a = find(a), b = find(b);
    if (a == b) return a;
    if (size_[a] < size_[b]) std::swap(a, b);
    parent_[b] = a;
    size_[a] += size_[b];
    return a;
  }

 private:
  std::vector<uint32_t> parent_, size_;
};

}  // namespace boundlod::detail
