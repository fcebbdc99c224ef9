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
// Memory (docs/memory.md): a cost is kept as its key, a float (float_below), and 16 bits of the
// remainder below the key (remainder_below), and the order is that of (key, remainder), ties by
// half-edge id: monotone in the cost, and as fine as 40 bits, so the order is the doubles' but
// for costs that agree to about 1e-12 (float keys alone tied far more often and reordered
// fandisk's flat regions: 2 % needed 108 triangles instead of 84). The costs only ORDER the collapses: the
// loop re-evaluates the edge it takes in full, and that evaluation's bound is the one recorded
// and compared with max_error; infinity (not collapsible) stays infinity and every finite cost
// stays finite (saturating at FLT_MAX), so the floats decide nothing else. A queued edge's key
// is in its heap node; a half-edge not queued keeps its last key in the 4 bytes that hold a
// queued one's heap index (slot_), told apart by one bit per half-edge (queued_); the
// remainders (remainder_) are read on key ties only.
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

// The largest float ≤ c (geom::float_down: c itself when a float holds it; the infinities stay,
// a finite c beyond the float range saturates).
float float_below(double c);
// c − float_below(c) in 1/65536ths of the key's float step, rounded down (0 where the key is
// infinite or FLT_MAX): for costs with the same key it is monotone in the cost (the difference
// is, and so are the division and rounding down).
uint16_t remainder_below(double c);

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
  // Puts h back at its last cost (push or set_cost), remainder included; nothing if it is queued.
  void requeue(uint32_t h);
  // Whether h would pop before g at their last costs (the queue's order, for queued or not).
  bool pops_before(uint32_t h, uint32_t g) const {
    const double ch = cost(h), cg = cost(g);
    if (ch != cg) return ch < cg;
    return remainder_[h] < remainder_[g] || (remainder_[h] == remainder_[g] && h < g);
  }

 private:
  struct Node {
    float key;  // the cost
    uint32_t h;
  };
  bool before(Node a, Node b) const {
    if (a.key != b.key) return a.key < b.key;
    const uint16_t ra = remainder_[a.h], rb = remainder_[b.h];
    return ra < rb || (ra == rb && a.h < b.h);
  }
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
  size_t high_water_ = 0;       // the largest size since the last release_unused
  std::vector<uint32_t> slot_;  // per half-edge: its index in heap_ if queued, else its cost's bits
  std::vector<bool> queued_;    // per half-edge: whether slot_ is an index
  // Per half-edge: remainder_below of its last cost. Zeroed by calloc, whose pages stay the
  // kernel's zero pages until a cost is pushed: not part of the setup's peak (docs/memory.md).
  std::unique_ptr<uint16_t[], void (*)(void*)> remainder_;
};

}  // namespace boundlod::detail
