#include "simplify/edge_queue.h"

#include <cmath>
#include <limits>

namespace boundlod::detail {

namespace {
constexpr std::align_val_t kLine{64};
template <class T>
void free_aligned(T* p) {
  ::operator delete[](p, kLine);
}
}  // namespace

float float_below(double c) {
  constexpr double kMax = std::numeric_limits<float>::max();
  if (c > kMax) return std::isinf(c) ? std::numeric_limits<float>::infinity() : std::numeric_limits<float>::max();
  if (c < -kMax) return -std::numeric_limits<float>::infinity();
  float f = static_cast<float>(c);  // in range: the nearest float, possibly above c
  if (static_cast<double>(f) > c) f = std::nextafter(f, -std::numeric_limits<float>::infinity());
  return f;
}

EdgeQueue::EdgeQueue(size_t half_edges)
    : storage_(static_cast<Node*>(::operator new[]((half_edges + 3) * sizeof(Node), kLine)), free_aligned<Node>),
      heap_(storage_.get() + 3),
      slot_(half_edges, kNone),
      cost_(half_edges, std::numeric_limits<double>::infinity()) {}

// Moves n up from index i (a hole) to where its parent pops before it.
void EdgeQueue::sift_up(size_t i, Node n) {
  while (i > 0) {
    const size_t parent = (i - 1) / 4;
    if (!before(n, heap_[parent])) break;
    place(i, heap_[parent]);
    i = parent;
  }
  place(i, n);
}

// Moves n down from index i (a hole) to where no child pops before it.
void EdgeQueue::sift_down(size_t i, Node n) {
  const size_t count = size_;
  for (;;) {
    const size_t first = 4 * i + 1;
    if (first >= count) break;
    size_t best = first;
    const size_t last = first + 4 < count ? first + 4 : count;
    for (size_t c = first + 1; c < last; ++c) best = before(heap_[c], heap_[best]) ? c : best;
    if (!before(heap_[best], n)) break;
    place(i, heap_[best]);
    i = best;
  }
  place(i, n);
}

void EdgeQueue::pop() {
  slot_[heap_[0].h] = kNone;
  const Node last = heap_[--size_];
  if (size_ > 0) sift_down(0, last);
}

void EdgeQueue::push(const QueueEntry& e) {
  cost_[e.h] = e.cost;
  const Node n{float_below(e.cost), e.h};
  const uint32_t at = slot_[e.h];
  if (at == kNone) {
    sift_up(size_++, n);
    return;
  }
  // Replace in place: the new key may belong above or below the old one's position.
  if (at > 0 && before(n, heap_[(at - 1) / 4]))
    sift_up(at, n);
  else
    sift_down(at, n);
}

}  // namespace boundlod::detail
