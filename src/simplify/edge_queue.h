// The greedy loop's priority queue (§3.1, §7.1): edges by increasing cost, ties by half-edge id.
//
// It holds at most one entry per half-edge: pushing an edge that is already queued replaces its
// entry (and moves it to its new place). A plain std::priority_queue would instead keep every
// superseded entry until it surfaced (each re-evaluation and each dirty mark adds one), so its
// heap outgrew the caches: on the bunny, popping from it was 6–7 % of the run's cycles (perf).
// Since the loop only ever uses an edge's latest entry, dropping the older ones on push changes
// nothing but the memory touched: the entries it pops, in order, are the same. For the same
// reason the loop needs no version stamp per entry: a queued entry is always its edge's latest.
//
// A 4-ary heap: half the levels of a binary one, and a node's four children share a cache line.
// Memory (docs/memory.md): the exact cost lives once per half-edge (cost_, which the caller also
// reads for edges not queued); a heap node holds the cost rounded DOWN to float and the half-edge,
// 8 bytes instead of 16. Rounding down is monotone, so a smaller float key means a smaller cost;
// equal float keys fall back to the exact costs. The order is exactly that of the doubles.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "mesh/index.h"

namespace boundlod::detail {

struct QueueEntry {
  double cost;
  uint32_t h;  // the edge's canonical half-edge
};

// a comes out before b: smaller cost, then smaller half-edge id (a strict total order per edge).
// Without branches: which way it goes is data, and the heap asks it several times per level.
inline bool pops_before(const QueueEntry& a, const QueueEntry& b) {
  return static_cast<int>(a.cost < b.cost) | (static_cast<int>(a.cost == b.cost) & static_cast<int>(a.h < b.h));
}

// The largest float ≤ c (c itself when a float holds it; −infinity and +infinity stay).
float float_below(double c);

class EdgeQueue {
 public:
  // Room for one entry per half-edge (see storage_); every cost starts at +infinity.
  explicit EdgeQueue(size_t half_edges);

  bool empty() const { return size_ == 0; }
  size_t size() const { return size_; }
  QueueEntry top() const { return {cost_[heap_[0].h], heap_[0].h}; }
  void pop();
  // Inserts e, or replaces the entry of e.h if it is queued; cost(e.h) becomes e.cost.
  void push(const QueueEntry& e);
  // The cost of h's entry while it is queued; otherwise the last one given (by push or set_cost).
  double cost(uint32_t h) const { return cost_[h]; }
  // For an h that is not queued (the entry's key would no longer match it otherwise).
  void set_cost(uint32_t h, double c) { cost_[h] = c; }

 private:
  struct Node {
    float key;  // float_below(cost_[h])
    uint32_t h;
  };
  // The order of pops_before on the exact costs, decided by the float keys when they differ.
  bool before(Node a, Node b) const {
    if (a.key != b.key) return a.key < b.key;
    const double ca = cost_[a.h], cb = cost_[b.h];
    return ca < cb || (ca == cb && a.h < b.h);
  }
  void place(size_t i, Node n) {
    heap_[i] = n;
    slot_[n.h] = static_cast<uint32_t>(i);
  }
  void sift_up(size_t i, Node n);
  void sift_down(size_t i, Node n);

  // The nodes, 8 bytes each, placed so that the four children 4i + 1 … 4i + 4 of every node fill
  // one aligned 32-byte half of a cache line: the storage is 64-byte aligned and the heap starts
  // 3 nodes in. Sized for every half-edge, but only the pages the heap reaches are ever touched.
  std::unique_ptr<Node[], void (*)(Node*)> storage_;
  Node* heap_;
  size_t size_ = 0;
  std::vector<uint32_t> slot_;  // per half-edge: its index in heap_, or kNone
  std::vector<double> cost_;    // per half-edge: see cost()
};

}  // namespace boundlod::detail
