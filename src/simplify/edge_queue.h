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
// Memory (docs/memory.md): a cost is kept as a float, rounded DOWN (float_below), and the order
// is that of the floats, ties by half-edge id. The costs only ORDER the collapses: the loop
// re-evaluates the edge it takes in full, and that evaluation's bound is the one recorded and
// compared with max_error; infinity (not collapsible) stays infinity and every finite cost stays
// finite (saturating at FLT_MAX), so the float decides nothing else. A queued edge's cost is in
// its heap node; a half-edge not queued keeps its last cost in the 4 bytes that hold a queued
// one's heap index (slot_), told apart by one bit per half-edge (queued_).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "mesh/index.h"

namespace boundlod::detail {

struct QueueEntry {
  double cost;  // from the queue: a float's value (float_below of the cost pushed)
  uint32_t h;   // the edge's canonical half-edge
};

// a comes out before b: smaller cost, then smaller half-edge id (a strict total order per edge).
// Without branches: which way it goes is data, and the heap asks it several times per level.
inline bool pops_before(const QueueEntry& a, const QueueEntry& b) {
  return static_cast<int>(a.cost < b.cost) | (static_cast<int>(a.cost == b.cost) & static_cast<int>(a.h < b.h));
}

// The largest float ≤ c (geom::float_down: c itself when a float holds it; the infinities stay,
// a finite c beyond the float range saturates).
float float_below(double c);

class EdgeQueue {
 public:
  // Room for one entry per half-edge (see storage_); every cost starts at +infinity.
  explicit EdgeQueue(size_t half_edges);

  bool empty() const { return size_ == 0; }
  size_t size() const { return size_; }
  QueueEntry top() const { return {heap_[0].key, heap_[0].h}; }
  void pop();
  // Inserts e, or replaces the entry of e.h if it is queued; cost(e.h) becomes float_below(e.cost).
  void push(const QueueEntry& e);
  // The cost of h's entry while it is queued; otherwise the last one given (by push or set_cost).
  double cost(uint32_t h) const;
  // For an h that is not queued (the entry's key would no longer match it otherwise).
  void set_cost(uint32_t h, double c);

 private:
  struct Node {
    float key;  // the cost
    uint32_t h;
  };
  static bool before(Node a, Node b) { return a.key < b.key || (a.key == b.key && a.h < b.h); }
  void place(size_t i, Node n) {
    heap_[i] = n;
    slot_[n.h] = static_cast<uint32_t>(i);
  }
  void sift_up(size_t i, Node n);
  void sift_down(size_t i, Node n);
  void release_unused();

  // The nodes, 8 bytes each, placed so that the four children 4i + 1 … 4i + 4 of every node fill
  // one aligned 32-byte half of a cache line: the storage is 64-byte aligned and the heap starts
  // 3 nodes in. Sized for every half-edge, but only the pages the heap reaches are touched, and
  // those the heap has shrunk away from are given back (release_unused).
  std::unique_ptr<Node[], void (*)(Node*)> storage_;
  Node* heap_;
  size_t size_ = 0;
  size_t high_water_ = 0;        // the largest size since the last release_unused
  std::vector<uint32_t> slot_;   // per half-edge: its index in heap_ if queued, else its cost's bits
  std::vector<bool> queued_;     // per half-edge: whether slot_ is an index
};

}  // namespace boundlod::detail
