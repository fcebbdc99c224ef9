#include "mapping/neighborhood.h"

#include <algorithm>

namespace boundlod {
namespace {

// The triangles around v (fan order, starting at its border edge if any).
void fan_triangles(const Connectivity& c, uint32_t v, std::vector<uint32_t>& tris) {
  thread_local std::vector<uint32_t> ring;
  outgoing_halfedges(c, v, ring);
  tris.clear();
  for (uint32_t h : ring) tris.push_back(tri_of(h));
}

}  // namespace

bool gather_neighborhood(const Connectivity& c, uint32_t h, EdgeNeighborhood& out) {
  out.ring.clear();
  out.old_tris.clear();
  out.old_tri_ids.clear();
  out.new_tri_ids.clear();
  out.fan_a.clear();
  out.fan_b.clear();
  out.a = c.origin(h);
  out.b = c.target(h);
  thread_local std::vector<uint32_t> tris_a, tris_b, all;
  fan_triangles(c, out.a, tris_a);
  fan_triangles(c, out.b, tris_b);
  all = tris_a;
  for (uint32_t t : tris_b)
    if (std::find(tris_a.begin(), tris_a.end(), t) == tris_a.end()) all.push_back(t);

  // g's link: every surviving triangle (x, y, g) contributes the directed edge x → y. Chain them.
  struct LinkEdge {
    uint32_t from, to, tri;
  };
  thread_local std::vector<LinkEdge> link;
  link.clear();
  for (uint32_t t : all) {
    const uint32_t* v = &c.he_vertex[3 * t];
    int k = -1, moved = 0;
    for (int i = 0; i < 3; ++i)
      if (v[i] == out.a || v[i] == out.b) k = i, ++moved;
    if (moved == 2) continue;  // a triangle of the collapsed edge: it dies
    link.push_back({v[(k + 1) % 3], v[(k + 2) % 3], t});
  }
  if (link.empty()) return false;
  // Start at a link edge whose origin has no incoming edge (open chain), else anywhere (cycle).
  size_t start = 0;
  out.closed = true;
  for (size_t i = 0; i < link.size(); ++i) {
    bool has_incoming = false;
    for (const LinkEdge& e : link) has_incoming |= e.to == link[i].from;
    if (!has_incoming) {
      start = i;
      out.closed = false;
      break;
    }
  }
  out.ring.push_back(link[start].from);
  out.new_tri_ids.push_back(link[start].tri);
  uint32_t cur = link[start].to;
  for (size_t steps = 1; steps < link.size(); ++steps) {
    auto it = std::find_if(link.begin(), link.end(), [cur](const LinkEdge& e) { return e.from == cur; });
    if (it == link.end()) return false;
    out.ring.push_back(cur);
    out.new_tri_ids.push_back(it->tri);
    cur = it->to;
  }
  if (out.closed) {
    if (cur != out.ring[0]) return false;
  } else {
    out.ring.push_back(cur);
  }
  // Each ring vertex once: otherwise the neighbourhood is not a disc.
  thread_local std::vector<uint32_t> sorted;
  sorted = out.ring;
  std::sort(sorted.begin(), sorted.end());
  if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) return false;
  for (uint32_t v : out.ring)
    if (v == out.a || v == out.b) return false;

  auto local = [&out](uint32_t v) {
    if (v == out.a) return 0;
    if (v == out.b) return 1;
    return 2 + static_cast<int>(std::find(out.ring.begin(), out.ring.end(), v) - out.ring.begin());
  };
  for (uint32_t t : all) {
    const uint32_t* v = &c.he_vertex[3 * t];
    const int k = static_cast<int>(out.old_tris.size());
    out.old_tris.push_back({local(v[0]), local(v[1]), local(v[2])});
    out.old_tri_ids.push_back(t);
    for (int i = 0; i < 3; ++i) {
      if (v[i] == out.a) out.fan_a.push_back(k);
      if (v[i] == out.b) out.fan_b.push_back(k);
    }
  }
  for (const auto& t : out.old_tris)
    for (int v : t)
      if (v >= 2 + out.ring_size()) return false;  // a vertex outside the ring: not a disc
  return true;
}

}  // namespace boundlod
