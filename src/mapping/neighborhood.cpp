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

namespace {

// g's link: every surviving triangle (x, y, g) contributes the directed edge x → y.
struct LinkEdge {
  uint32_t from, to, tri;
  int pos = -1;  // the ring position of `from` once chained
};

// Chains the link edges into out.ring / out.new_tri_ids. They come in fan order around a, then
// around b, so the next edge is almost always the following one: look there first.
bool chain_link(std::vector<LinkEdge>& link, bool may_be_open, EdgeNeighborhood& out) {
  // Start at a link edge whose origin has no incoming edge (open chain), else anywhere (cycle).
  size_t start = 0;
  out.closed = true;
  for (size_t i = 0; may_be_open && i < link.size(); ++i) {
    bool has_incoming = false;
    for (const LinkEdge& e : link) has_incoming |= e.to == link[i].from;
    if (!has_incoming) {
      start = i;
      out.closed = false;
      break;
    }
  }
  size_t i = start;
  for (size_t steps = 0; steps < link.size(); ++steps) {
    if (link[i].pos >= 0) return false;  // visited twice: not a single chain
    link[i].pos = static_cast<int>(out.ring.size());
    out.ring.push_back(link[i].from);
    out.new_tri_ids.push_back(link[i].tri);
    if (steps + 1 == link.size()) break;
    const uint32_t cur = link[i].to;
    size_t next = (i + 1) % link.size();
    if (link[next].from != cur) {
      auto it = std::find_if(link.begin(), link.end(), [cur](const LinkEdge& e) { return e.from == cur; });
      if (it == link.end()) return false;
      next = static_cast<size_t>(it - link.begin());
    }
    i = next;
  }
  const uint32_t last = link[i].to;
  if (out.closed) return last == out.ring[0];
  out.ring.push_back(last);
  return true;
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
  // The triangles of edge a–b are in both fans.
  const uint32_t t0 = tri_of(h), t1 = c.twin[h] == kNone ? kNone : tri_of(c.twin[h]);
  all = tris_a;
  for (uint32_t t : tris_b)
    if (t != t0 && t != t1) all.push_back(t);

  thread_local std::vector<LinkEdge> link;
  thread_local std::vector<int> link_of;  // per entry of `all`: its link edge, or −1 (it dies)
  link.clear();
  link_of.clear();
  for (uint32_t t : all) {
    const uint32_t* v = &c.he_vertex[3 * t];
    int k = -1, moved = 0;
    for (int i = 0; i < 3; ++i)
      if (v[i] == out.a || v[i] == out.b) k = i, ++moved;
    if (moved == 2) {  // a triangle of the collapsed edge: it dies
      link_of.push_back(-1);
      continue;
    }
    link_of.push_back(static_cast<int>(link.size()));
    link.push_back({v[(k + 1) % 3], v[(k + 2) % 3], t});
  }
  if (link.empty()) return false;
  if (!chain_link(link, c.is_border_vertex(out.a) || c.is_border_vertex(out.b), out)) return false;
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
  const int m = out.ring_size();
  for (size_t n = 0; n < all.size(); ++n) {
    const uint32_t* v = &c.he_vertex[3 * all[n]];
    const int k = static_cast<int>(out.old_tris.size());
    std::array<int, 3> lt;
    if (link_of[n] < 0) {
      lt = {local(v[0]), local(v[1]), local(v[2])};
    } else {
      // A surviving triangle (g's end, from, to): from is at ring position pos, to follows it.
      const int pos = link[link_of[n]].pos;
      for (int i = 0; i < 3; ++i)
        lt[i] = v[i] == out.a ? 0 : v[i] == out.b ? 1 : v[i] == link[link_of[n]].from ? 2 + pos : 2 + (pos + 1) % m;
    }
    out.old_tris.push_back(lt);
    out.old_tri_ids.push_back(all[n]);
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
