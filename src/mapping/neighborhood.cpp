#include "mapping/neighborhood.h"

#include <algorithm>

namespace boundlod {

bool gather_interior_neighborhood(const Connectivity& c, uint32_t h, EdgeNeighborhood& out) {
  out.ring.clear();
  out.old_tris.clear();
  out.old_tri_ids.clear();
  out.new_tri_ids.clear();
  out.fan_a.clear();
  out.fan_b.clear();
  out.a = c.origin(h);
  out.b = c.target(h);
  const uint32_t th = c.twin[h];
  if (th == kNone) return false;
  // ccw around a from a→b: targets b, c, ..., d; then ccw around b from b→a: a, d, ..., c.
  // The polygon is c ... d (a's side) followed by the vertices strictly between d and c (b's side).
  thread_local std::vector<uint32_t> around_a, around_b;  // outgoing half-edges
  around_a.clear();
  around_b.clear();
  for (uint32_t g = h;;) {
    around_a.push_back(g);
    g = c.ccw_next(g);
    if (g == kNone) return false;
    if (g == h) break;
  }
  for (uint32_t g = th;;) {
    around_b.push_back(g);
    g = c.ccw_next(g);
    if (g == kNone) return false;
    if (g == th) break;
  }
  // Ring: targets of around_a[1..] (c ... d), then targets of around_b[2 .. size-2] (strictly
  // after d and before c). Its size is valence(a) + valence(b) - 4.
  for (size_t i = 1; i < around_a.size(); ++i) out.ring.push_back(c.target(around_a[i]));
  for (size_t i = 2; i + 1 < around_b.size(); ++i) out.ring.push_back(c.target(around_b[i]));
  // A vertex twice on the ring means the neighbourhood is not a disc.
  thread_local std::vector<uint32_t> sorted;
  sorted = out.ring;
  std::sort(sorted.begin(), sorted.end());
  if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) return false;

  const int m = out.ring_size();
  auto local_of_ring = [](size_t i) { return static_cast<int>(2 + i); };
  out.new_tri_ids.assign(m, kNone);
  // a's fan: triangle of around_a[i] is (a, target(around_a[i]), target(around_a[i+1])).
  for (size_t i = 0; i < around_a.size(); ++i) {
    uint32_t t = tri_of(around_a[i]);
    out.fan_a.push_back(static_cast<int>(out.old_tris.size()));
    out.old_tri_ids.push_back(t);
    if (i == 0) {
      out.old_tris.push_back({0, 1, local_of_ring(0)});  // (a, b, c)
    } else {
      int x = local_of_ring(i - 1), y = (i + 1 < around_a.size()) ? local_of_ring(i) : 1;
      out.old_tris.push_back({0, x, y});  // the last one is (a, d, b)
      if (y != 1) out.new_tri_ids[i - 1] = t;
    }
  }
  // b's fan without the two shared triangles: around_b[1] starts (b, d, ...).
  const size_t na = around_a.size();  // ring positions 0 .. na-2 are a's side; d = ring[na-2]
  out.fan_b.push_back(0);                                   // (a, b, c) belongs to both fans
  out.fan_b.push_back(static_cast<int>(around_a.size() - 1));  // (a, d, b) too
  for (size_t i = 1; i + 1 < around_b.size(); ++i) {
    uint32_t t = tri_of(around_b[i]);
    size_t pos = na - 2 + (i - 1);  // ring index of target(around_b[i]); i = 1 is d
    int x = local_of_ring(pos), y = local_of_ring((pos + 1) % m);
    out.fan_b.push_back(static_cast<int>(out.old_tris.size()));
    out.old_tri_ids.push_back(t);
    out.old_tris.push_back({1, x, y});
    out.new_tri_ids[pos] = t;
  }
  for (uint32_t t : out.new_tri_ids)
    if (t == kNone) return false;
  return true;
}

}  // namespace boundlod
