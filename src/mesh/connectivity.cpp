#include "mesh/connectivity.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace boundlod::detail {
namespace {

// Rotates cw from an outgoing half-edge of v until the border (or the start) so that vertex_he[v]
// is the outgoing border half-edge when v is on a border.
uint32_t rewind_to_border(const Connectivity& c, uint32_t h) {
  uint32_t start = h;
  while (c.twin[h] != kNone) {
    h = next_he(c.twin[h]);
    if (h == start) return start;
  }
  return h;
}

// The half-edges grouped by origin vertex (counting sort: a group lists its half-edges by
// increasing id), then each group sorted by target: a directed edge is a binary search, and a
// repeated one is two neighbours. 4 bytes per half-edge and per vertex; the hash map of directed
// edges this replaces took about 50 bytes per half-edge, the peak of a simplification's setup
// (docs/memory.md).
struct OutgoingTable {
  std::vector<uint32_t> start;  // group v is he[start[v], start[v + 1])
  std::vector<uint32_t> he;
};

// Over the half-edges [0, count), whose origins are known to be in range.
OutgoingTable outgoing_table(const Connectivity& c, size_t count, size_t num_vertices) {
  OutgoingTable t;
  t.start.assign(num_vertices + 1, 0);
  for (size_t h = 0; h < count; ++h) ++t.start[c.he_vertex[h] + 1];
  for (size_t v = 0; v < num_vertices; ++v) t.start[v + 1] += t.start[v];
  t.he.resize(count);
  std::vector<uint32_t> fill(t.start.begin(), t.start.end() - 1);
  for (size_t h = 0; h < count; ++h) t.he[fill[c.he_vertex[h]]++] = static_cast<uint32_t>(h);
  return t;
}

// The first half-edge (by id) whose directed edge an earlier one already has, or kNone; then
// sorts every group by (target, id).
uint32_t sort_and_find_repeat(const std::vector<Tri>& triangles, OutgoingTable& t) {
  auto target = [&](uint32_t h) { return triangles[h / 3][(h % 3 + 1) % 3]; };
  uint32_t first = kNone;
  for (size_t v = 0; v + 1 < t.start.size(); ++v) {
    auto b = t.he.begin() + t.start[v], e = t.he.begin() + t.start[v + 1];
    std::sort(b, e, [&](uint32_t x, uint32_t y) { return target(x) != target(y) ? target(x) < target(y) : x < y; });
    for (auto it = b; it != e && it + 1 != e; ++it)
      if (target(*it) == target(*(it + 1))) first = std::min(first, *(it + 1));
  }
  return first;
}

// The half-edge from a to b in the sorted table, or kNone.
uint32_t find_directed(const OutgoingTable& t, const std::vector<Tri>& triangles, uint32_t a, uint32_t b) {
  auto target = [&](uint32_t h) { return triangles[h / 3][(h % 3 + 1) % 3]; };
  auto b0 = t.he.begin() + t.start[a], e0 = t.he.begin() + t.start[a + 1];
  auto it = std::lower_bound(b0, e0, b, [&](uint32_t h, uint32_t v) { return target(h) < v; });
  return it != e0 && target(*it) == b ? *it : kNone;
}

}  // namespace

Connectivity build_connectivity(const std::vector<Tri>& triangles, size_t num_vertices) {
  Connectivity c;
  const size_t nh = triangles.size() * 3;
  c.he_vertex.resize(nh);
  c.twin.assign(nh, kNone);
  c.vertex_he.assign(num_vertices, kNone);
  c.tri_alive.assign(triangles.size(), 1);
  c.alive_triangles = static_cast<uint32_t>(triangles.size());

  // The checks in the order of a scan of the triangles (degenerate, then per corner: index range,
  // repeated directed edge): the first bad degenerate or out-of-range corner ends the scan, and a
  // repeated edge before it is reported instead.
  std::string bad;
  size_t scanned = nh;  // half-edges before the first bad corner
  for (size_t t = 0; t < triangles.size() && bad.empty(); ++t) {
    const Tri& tri = triangles[t];
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) {
      bad = "triangle " + std::to_string(t) + " repeats a vertex";
      scanned = 3 * t;
      break;
    }
    for (int k = 0; k < 3; ++k) {
      if (tri[k] >= num_vertices) {
        bad = "triangle " + std::to_string(t) + " index out of range";
        scanned = 3 * t + k;
        break;
      }
      c.he_vertex[3 * t + k] = tri[k];
    }
  }
  OutgoingTable table = outgoing_table(c, scanned, num_vertices);
  const uint32_t repeat = sort_and_find_repeat(triangles, table);
  if (repeat != kNone) {
    const Tri& tri = triangles[repeat / 3];
    const uint32_t k = repeat % 3;
    throw std::invalid_argument("edge " + std::to_string(tri[k]) + "-" + std::to_string(tri[(k + 1) % 3]) +
                                " is non-manifold or inconsistently oriented (triangle " + std::to_string(repeat / 3) +
                                ")");
  }
  if (!bad.empty()) throw std::invalid_argument(bad);
  for (uint32_t h = 0; h < nh; ++h) c.twin[h] = find_directed(table, triangles, c.target(h), c.origin(h));
  for (uint32_t h = 0; h < nh; ++h)
    if (c.vertex_he[c.origin(h)] == kNone || c.twin[h] == kNone) c.vertex_he[c.origin(h)] = h;
  // A vertex is manifold iff the walk from its vertex_he visits all its outgoing half-edges.
  std::vector<uint32_t> ring;
  for (uint32_t v = 0; v < num_vertices; ++v) {
    if (c.vertex_he[v] == kNone) continue;
    outgoing_halfedges(c, v, ring);
    const uint32_t seen = table.start[v + 1] - table.start[v];
    if (ring.size() != seen)
      throw std::invalid_argument("vertex " + std::to_string(v) + " is non-manifold (" + std::to_string(seen) +
                                  " triangles in more than one fan)");
  }
  return c;
}

void outgoing_halfedges(const Connectivity& c, uint32_t v, std::vector<uint32_t>& out) {
  out.clear();
  uint32_t start = c.vertex_he[v];
  if (start == kNone) return;
  uint32_t h = start;
  do {
    out.push_back(h);
    h = c.ccw_next(h);
  } while (h != kNone && h != start);
}

int valence(const Connectivity& c, uint32_t v) {
  int n = 0;
  uint32_t start = c.vertex_he[v], h = start;
  if (start == kNone) return 0;
  do {
    ++n;
    h = c.ccw_next(h);
  } while (h != kNone && h != start);
  return h == kNone ? n + 1 : n;
}

uint32_t find_halfedge(const Connectivity& c, uint32_t a, uint32_t b) {
  uint32_t start = c.vertex_he[a], h = start;
  if (start == kNone) return kNone;
  do {
    if (c.target(h) == b) return h;
    h = c.ccw_next(h);
  } while (h != kNone && h != start);
  return kNone;
}

bool link_condition(const Connectivity& c, uint32_t h, LinkScratch& scratch) {
  const uint32_t a = c.origin(h), b = c.target(h);
  const bool border_edge = c.is_border_edge(h);
  const bool a_border = c.is_border_vertex(a), b_border = c.is_border_vertex(b);
  // An interior edge joining two border vertices would pinch the surface: the virtual vertex is a
  // common neighbour that is not in the edge's link.
  if (!border_edge && a_border && b_border) return false;
  // Neighbours of a (including the far end of its last border edge).
  std::vector<uint32_t>& na = scratch.around_a;
  std::vector<uint32_t>& nb = scratch.around_b;
  na.clear();
  nb.clear();
  auto neighbours = [&c](uint32_t v, std::vector<uint32_t>& out) {
    uint32_t start = c.vertex_he[v], g = start, last = kNone;
    do {
      out.push_back(c.target(g));
      last = g;
      g = c.ccw_next(g);
    } while (g != kNone && g != start);
    if (g == kNone) out.push_back(c.origin(prev_he(last)));
  };
  neighbours(a, na);
  neighbours(b, nb);
  const uint32_t opp0 = c.origin(prev_he(h));
  const uint32_t opp1 = border_edge ? kNone : c.origin(prev_he(c.twin[h]));
  int common = 0;
  for (uint32_t x : na) {
    if (x == b) continue;
    if (std::find(nb.begin(), nb.end(), x) == nb.end()) continue;
    if (x != opp0 && x != opp1) return false;
    ++common;
  }
  if (common != (border_edge ? 1 : 2)) return false;
  // Edges of the links: for an interior edge, both ends of valence 3 means a tetrahedron; for a
  // border edge, a triangle whose three edges are all border is an isolated triangle.
  if (!border_edge) {
    // (Interior ends: the neighbour lists are the valences.)
    if (!a_border && !b_border && na.size() == 3 && nb.size() == 3) return false;
  } else {
    if (c.twin[next_he(h)] == kNone && c.twin[prev_he(h)] == kNone) return false;
  }
  return true;
}

void collapse_edge(Connectivity& c, uint32_t h) {
  const uint32_t a = c.origin(h), b = c.target(h);
  std::vector<uint32_t> ring;
  outgoing_halfedges(c, b, ring);
  for (uint32_t g : ring) c.he_vertex[g] = a;

  auto glue = [&c](uint32_t x, uint32_t y) {
    if (x != kNone) c.twin[x] = y;
    if (y != kNone) c.twin[y] = x;
  };
  const uint32_t t1h = c.twin[h];
  const uint32_t o1 = c.twin[next_he(h)], o2 = c.twin[prev_he(h)];
  const uint32_t vc = c.origin(prev_he(h));
  glue(o1, o2);
  c.tri_alive[tri_of(h)] = 0;
  --c.alive_triangles;
  uint32_t o3 = kNone, o4 = kNone, vd = kNone;
  if (t1h != kNone) {
    o3 = c.twin[next_he(t1h)];
    o4 = c.twin[prev_he(t1h)];
    vd = c.origin(prev_he(t1h));
    glue(o3, o4);
    c.tri_alive[tri_of(t1h)] = 0;
    --c.alive_triangles;
  }
  c.vertex_he[b] = kNone;
  // Fresh outgoing half-edges for the vertices whose stored one may have died (see the sketch in
  // the header: o2 = a→c, o4 = a→d, o1 = c→a, o3 = d→a after re-labelling).
  auto first = [](std::initializer_list<uint32_t> hs) {
    for (uint32_t x : hs)
      if (x != kNone) return x;
    return kNone;
  };
  c.vertex_he[a] = first({o2, o4, o1 != kNone ? next_he(o1) : kNone, o3 != kNone ? next_he(o3) : kNone});
  c.vertex_he[vc] = first({o1, o2 != kNone ? next_he(o2) : kNone});
  if (c.vertex_he[a] != kNone) c.vertex_he[a] = rewind_to_border(c, c.vertex_he[a]);
  if (c.vertex_he[vc] != kNone) c.vertex_he[vc] = rewind_to_border(c, c.vertex_he[vc]);
  if (vd != kNone) {
    c.vertex_he[vd] = first({o3, o4 != kNone ? next_he(o4) : kNone});
    if (c.vertex_he[vd] != kNone) c.vertex_he[vd] = rewind_to_border(c, c.vertex_he[vd]);
  }
}

namespace {

// Checks one vertex's fan: alive, twins symmetric and opposite, a single fan, no repeated
// neighbour, border half-edge stored for border vertices.
std::string validate_vertex(const Connectivity& c, uint32_t v) {
  const uint32_t h0 = c.vertex_he[v];
  if (h0 == kNone) return {};
  if (!c.tri_alive[tri_of(h0)] || c.origin(h0) != v) return "vertex_he of " + std::to_string(v) + " is stale";
  std::vector<uint32_t> ring, nbrs;
  outgoing_halfedges(c, v, ring);
  for (uint32_t h : ring) {
    if (!c.tri_alive[tri_of(h)]) return "fan of " + std::to_string(v) + " reaches a dead triangle";
    if (c.origin(h) != v) return "fan of " + std::to_string(v) + " is not around it";
    for (uint32_t e : {h, prev_he(h)}) {
      uint32_t g = c.twin[e];
      if (g == kNone) continue;
      if (!c.tri_alive[tri_of(g)] || c.twin[g] != e || c.origin(g) != c.target(e))
        return "twin of half-edge " + std::to_string(e) + " is inconsistent";
    }
    nbrs.push_back(c.target(h));
  }
  if (c.twin[prev_he(ring.back())] == kNone) nbrs.push_back(c.origin(prev_he(ring.back())));
  std::sort(nbrs.begin(), nbrs.end());
  if (std::adjacent_find(nbrs.begin(), nbrs.end()) != nbrs.end())
    return "vertex " + std::to_string(v) + " has a repeated neighbour";
  return {};
}

}  // namespace

std::string validate_around(const Connectivity& c, uint32_t v) {
  std::string problem = validate_vertex(c, v);
  if (!problem.empty() || c.vertex_he[v] == kNone) return problem;
  std::vector<uint32_t> ring;
  outgoing_halfedges(c, v, ring);
  for (uint32_t h : ring)
    for (uint32_t w : {c.target(h), c.origin(prev_he(h))})
      if (problem = validate_vertex(c, w); !problem.empty()) return problem;
  return {};
}

std::string validate_connectivity(const Connectivity& c) {
  const auto nh = static_cast<uint32_t>(c.he_vertex.size());
  std::vector<uint32_t> count(c.vertex_he.size(), 0), ring;
  uint32_t alive = 0;
  for (uint32_t t = 0; t < c.tri_alive.size(); ++t) {
    if (!c.tri_alive[t]) continue;
    ++alive;
    for (uint32_t h = 3 * t; h < 3 * t + 3; ++h) {
      uint32_t g = c.twin[h];
      ++count[c.origin(h)];
      if (c.origin(h) == c.target(h)) return "half-edge " + std::to_string(h) + " is a loop";
      if (g == kNone) continue;
      if (g >= nh || !c.tri_alive[tri_of(g)]) return "half-edge " + std::to_string(h) + " twins a dead triangle";
      if (c.twin[g] != h) return "twin of " + std::to_string(h) + " is not symmetric";
      if (c.origin(g) != c.target(h) || c.target(g) != c.origin(h))
        return "twin of " + std::to_string(h) + " does not run the other way";
    }
  }
  if (alive != c.alive_triangles) return "alive triangle count is stale";
  for (uint32_t v = 0; v < c.vertex_he.size(); ++v) {
    uint32_t h = c.vertex_he[v];
    if (h == kNone) {
      if (count[v] != 0) return "vertex " + std::to_string(v) + " has triangles but no half-edge";
      continue;
    }
    if (!c.tri_alive[tri_of(h)] || c.origin(h) != v) return "vertex_he of " + std::to_string(v) + " is stale";
    bool has_border = false;
    outgoing_halfedges(c, v, ring);
    for (uint32_t g : ring) has_border |= c.twin[g] == kNone;
    if (ring.size() != count[v]) return "vertex " + std::to_string(v) + " is not a single fan";
    if (has_border && c.twin[h] != kNone)
      return "vertex_he of border vertex " + std::to_string(v) + " is not the border one";
    // Each neighbour appears once: a repeated one would be a non-manifold edge.
    std::vector<uint32_t> nbrs;
    nbrs.reserve(ring.size());
    for (uint32_t g : ring) nbrs.push_back(c.target(g));
    std::sort(nbrs.begin(), nbrs.end());
    if (std::adjacent_find(nbrs.begin(), nbrs.end()) != nbrs.end())
      return "vertex " + std::to_string(v) + " has a repeated neighbour";
  }
  return {};
}

}  // namespace boundlod::detail
