#include "mapping/neighborhood.h"

#include <algorithm>

namespace boundlod {
namespace {

// Appends the triangles around v (fan order, starting at its border edge if any), except the
// ones given (the triangles of edge a–b, which are in both fans).
void append_fan(const Connectivity& c, uint32_t v, uint32_t skip0, uint32_t skip1, std::vector<uint32_t>& tris) {
  const uint32_t start = c.vertex_he[v];
  if (start == kNone) return;
  uint32_t h = start;
  do {
    const uint32_t t = tri_of(h);
    if (t != skip0 && t != skip1) tris.push_back(t);
    h = c.ccw_next(h);
  } while (h != kNone && h != start);
}

// True if some value occurs twice in v (quadratic for the usual small rings, else sorted).
bool has_duplicate(const std::vector<uint32_t>& v) {
  if (v.size() <= 32) {
    for (size_t i = 1; i < v.size(); ++i)
      for (size_t j = 0; j < i; ++j)
        if (v[i] == v[j]) return true;
    return false;
  }
  thread_local std::vector<uint32_t> sorted;
  sorted = v;
  std::sort(sorted.begin(), sorted.end());
  return std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end();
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
    size_t next = i + 1 == link.size() ? 0 : i + 1;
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
  thread_local std::vector<uint32_t> all;
  all.clear();
  // The triangles of edge a–b are in both fans: a's fan has them, b's skips them.
  const uint32_t t0 = tri_of(h), t1 = c.twin[h] == kNone ? kNone : tri_of(c.twin[h]);
  append_fan(c, out.a, kNone, kNone, all);
  append_fan(c, out.b, t0, t1, all);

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
  if (has_duplicate(out.ring)) return false;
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
