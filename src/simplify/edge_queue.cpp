#include "simplify/edge_queue.h"

namespace boundlod {

// Moves e up from index i (a hole) to where its parent pops before it.
void EdgeQueue::sift_up(size_t i, QueueEntry e) {
  while (i > 0) {
    const size_t parent = (i - 1) / 4;
    if (!pops_before(e, heap_[parent])) break;
    place(i, heap_[parent]);
    i = parent;
  }
  place(i, e);
}

// Moves e down from index i (a hole) to where no child pops before it.
void EdgeQueue::sift_down(size_t i, QueueEntry e) {
  const size_t n = heap_.size();
  for (;;) {
    const size_t first = 4 * i + 1;
    if (first >= n) break;
    size_t best = first;
    const size_t last = first + 4 < n ? first + 4 : n;
    for (size_t c = first + 1; c < last; ++c) best = pops_before(heap_[c], heap_[best]) ? c : best;
    if (!pops_before(heap_[best], e)) break;
    place(i, heap_[best]);
    i = best;
  }
  place(i, e);
}

void EdgeQueue::pop() {
  slot_[heap_.front().h] = kAbsent;
  const QueueEntry last = heap_.back();
  heap_.pop_back();
  if (!heap_.empty()) sift_down(0, last);
}

void EdgeQueue::push(const QueueEntry& e) {
  const uint32_t at = slot_[e.h];
  if (at == kAbsent) {
    heap_.push_back(e);
    sift_up(heap_.size() - 1, e);
    return;
  }
  // Replace in place: the new key may belong above or below the old one's position.
  if (at > 0 && pops_before(e, heap_[(at - 1) / 4])) sift_up(at, e);
  else sift_down(at, e);
}

}  // namespace boundlod
