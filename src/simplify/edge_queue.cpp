#include "simplify/edge_queue.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <new>

#ifdef __linux__
#include <sys/mman.h>
#include <unistd.h>
#endif

#include "geom/round_up.h"

namespace boundlod::detail {

namespace {
constexpr std::align_val_t kLine{64};
template <class T>
void free_aligned(T* p) {
  ::operator delete[](p, kLine);
}
// Pages are given back once the heap has shrunk this far below its high water (a system call
// per MiB of nodes: nothing against the evaluations that shrink it).
constexpr size_t kReleaseBytes = size_t{1} << 20;
}  // namespace

float float_below(double c) { return geom::float_down(c); }

uint16_t remainder_below(double c) {
  const float key = float_below(c);
  const double step = static_cast<double>(std::nextafter(key, std::numeric_limits<float>::infinity())) - key;
  if (!std::isfinite(step)) return 0;  // key infinite or FLT_MAX: a saturated cost
  const double units = std::floor((c - key) / step * 65536.0);
  return units >= 65535.0 ? uint16_t{65535} : static_cast<uint16_t>(units);
}

EdgeQueue::EdgeQueue(size_t half_edges)
    : storage_(static_cast<Node*>(::operator new[]((half_edges + 3) * sizeof(Node), kLine)), free_aligned<Node>),
      heap_(storage_.get() + 3),
      slot_(half_edges, std::bit_cast<uint32_t>(std::numeric_limits<float>::infinity())),
      queued_(half_edges, false),
      remainder_(static_cast<uint16_t*>(std::calloc(half_edges + 1, sizeof(uint16_t))), std::free) {
  if (!remainder_) throw std::bad_alloc();
}

double EdgeQueue::cost(uint32_t h) const { return queued_[h] ? heap_[slot_[h]].key : std::bit_cast<float>(slot_[h]); }

void EdgeQueue::set_cost(uint32_t h, double c) {
  if (queued_[h]) return;
  slot_[h] = std::bit_cast<uint32_t>(float_below(c));
  remainder_[h] = remainder_below(c);
}

void EdgeQueue::requeue(uint32_t h) {
  if (queued_[h]) return;
  const Node n{std::bit_cast<float>(slot_[h]), h};
  queued_[h] = true;
  sift_up(size_++, n);
  if (size_ > high_water_) high_water_ = size_;
}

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

// Memory (docs/memory.md): the heap starts with every edge and shrinks as edges die, while the
// loop's steps grow; the whole pages past the heap's end are returned to the system (they read
// as zeros if the heap grows back, and are overwritten before they are read).
void EdgeQueue::release_unused() {
#ifdef __linux__
  // Offsets from the heap's start (pointer arithmetic on it, not integers cast to pointers).
  const auto page = static_cast<uintptr_t>(sysconf(_SC_PAGESIZE));
  char* const base = reinterpret_cast<char*>(heap_);
  const uintptr_t start = reinterpret_cast<uintptr_t>(base);
  const uintptr_t from = (start + size_ * sizeof(Node) + page - 1) / page * page;  // addresses
  const uintptr_t to = (start + high_water_ * sizeof(Node)) / page * page;
  if (to > from) madvise(base + (from - start), to - from, MADV_DONTNEED);  // from ≥ start
#endif
  high_water_ = size_;
}

void EdgeQueue::pop() {
  const Node top = heap_[0];
  queued_[top.h] = false;
  slot_[top.h] = std::bit_cast<uint32_t>(top.key);
  const Node last = heap_[--size_];
  if (size_ > 0) sift_down(0, last);
  if ((high_water_ - size_) * sizeof(Node) >= kReleaseBytes) release_unused();
}

void EdgeQueue::push(const QueueEntry& e) {
  const Node n{float_below(e.cost), e.h};
  remainder_[e.h] = remainder_below(e.cost);  // before the sift, which reads it
  if (!queued_[e.h]) {
    queued_[e.h] = true;
    sift_up(size_++, n);
    if (size_ > high_water_) high_water_ = size_;
    return;
  }
  // Replace in place: the new key may belong above or below the old one's position.
  const uint32_t at = slot_[e.h];
  if (at > 0 && before(n, heap_[(at - 1) / 4]))
    sift_up(at, n);
  else
    sift_down(at, n);
}

}  // namespace boundlod::detail
