#include "mesh/split.h"

#include <algorithm>
#include <array>
#include <numeric>
#include <unordered_map>
#include <vector>

namespace boundlod {
namespace {

uint64_t undirected_key(uint32_t a, uint32_t b) {
  return a < b ? (static_cast<uint64_t>(a) << 32) | b : (static_cast<uint64_t>(b) << 32) | a;
}

struct EdgeUse {
  uint32_t tri;
  uint8_t corner;  // the edge runs from corner to corner+1 of tri
};

void reverse(Mesh& m, uint32_t t) {
  std::swap(m.triangles[t][1], m.triangles[t][2]);
  if (m.has_uvs()) std::swap(m.uv_triangles[t][1], m.uv_triangles[t][2]);
  if (m.has_normals()) std::swap(m.normal_triangles[t][1], m.normal_triangles[t][2]);
  if (m.has_colors()) std::swap(m.color_triangles[t][1], m.color_triangles[t][2]);
}

void drop_bad_triangles(Mesh& m, SplitStats& stats) {
  std::unordered_map<uint64_t, std::vector<uint32_t>> by_hash;
  std::vector<uint8_t> keep(m.triangles.size(), 1);
  for (uint32_t t = 0; t < m.triangles.size(); ++t) {
    Tri s = m.triangles[t];
    if (s[0] == s[1] || s[1] == s[2] || s[0] == s[2]) {
      keep[t] = 0;
      ++stats.dropped_degenerate;
      continue;
    }
    std::sort(s.begin(), s.end());
    uint64_t h = (static_cast<uint64_t>(s[0]) * 0x9e3779b97f4a7c15ull) ^ (static_cast<uint64_t>(s[1]) << 21) ^ s[2];
    auto& bucket = by_hash[h];
    bool dup = false;
    for (uint32_t o : bucket) {
      Tri so = m.triangles[o];
      std::sort(so.begin(), so.end());
      dup |= so == s;
    }
    if (dup) {
      keep[t] = 0;
      ++stats.dropped_duplicate;
    } else {
      bucket.push_back(t);
    }
  }
  auto compact = [&keep](std::vector<Tri>& v) {
    if (v.empty()) return;
    size_t w = 0;
    for (size_t t = 0; t < v.size(); ++t)
      if (keep[t]) v[w++] = v[t];
    v.resize(w);
  };
  compact(m.triangles);
  compact(m.uv_triangles);
  compact(m.normal_triangles);
  compact(m.color_triangles);
}

std::unordered_map<uint64_t, std::vector<EdgeUse>> edge_uses(const Mesh& m) {
  std::unordered_map<uint64_t, std::vector<EdgeUse>> uses;
  uses.reserve(m.triangles.size() * 2);
  for (uint32_t t = 0; t < m.triangles.size(); ++t)
    for (uint8_t k = 0; k < 3; ++k)
      uses[undirected_key(m.triangles[t][k], m.triangles[t][(k + 1) % 3])].push_back({t, k});
  return uses;
}

// Direction of the edge in a use: +1 if it runs low→high vertex id.
int direction(const Mesh& m, EdgeUse u) {
  return m.triangles[u.tri][u.corner] < m.triangles[u.tri][(u.corner + 1) % 3] ? 1 : -1;
}

// Breadth-first orientation across two-triangle edges: a neighbour traversing the shared edge in
// the same direction is flipped, unless it was already fixed (then the piece is non-orientable
// there, and the edge will be cut).
void orient_consistently(Mesh& m, const std::unordered_map<uint64_t, std::vector<EdgeUse>>& uses, SplitStats& stats) {
  const auto n = static_cast<uint32_t>(m.triangles.size());
  std::vector<uint8_t> fixed(n, 0);
  std::vector<uint32_t> queue;
  for (uint32_t seed = 0; seed < n; ++seed) {
    if (fixed[seed]) continue;
    fixed[seed] = 1;
    queue.assign(1, seed);
    while (!queue.empty()) {
      uint32_t t = queue.back();
      queue.pop_back();
      for (int k = 0; k < 3; ++k) {
        const auto& list = uses.at(undirected_key(m.triangles[t][k], m.triangles[t][(k + 1) % 3]));
        if (list.size() != 2) continue;
        const EdgeUse other = list[0].tri == t ? list[1] : list[0];
        if (fixed[other.tri]) continue;
        // Re-read the corner of the edge in `other`: reversing triangles moves corners.
        const Tri& o = m.triangles[other.tri];
        const uint32_t a = m.triangles[t][k], b = m.triangles[t][(k + 1) % 3];
        bool same = (o[0] == a && o[1] == b) || (o[1] == a && o[2] == b) || (o[2] == a && o[0] == b);
        if (same) {
          reverse(m, other.tri);
          ++stats.flipped;
        }
        fixed[other.tri] = 1;
        queue.push_back(other.tri);
      }
    }
  }
}

uint32_t find(std::vector<uint32_t>& parent, uint32_t x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

}  // namespace

SplitStats make_manifold(Mesh& m) {
  SplitStats stats;
  drop_bad_triangles(m, stats);
  orient_consistently(m, edge_uses(m), stats);
  const auto uses = edge_uses(m);  // corners moved by the flips
  // Union the corners of a vertex across every joinable edge (two uses, opposite directions).
  const auto nc = static_cast<uint32_t>(m.triangles.size() * 3);
  std::vector<uint32_t> parent(nc);
  std::iota(parent.begin(), parent.end(), 0u);
  for (const auto& [key, list] : uses) {
    if (list.size() == 1) continue;  // an ordinary border edge
    if (list.size() != 2 || direction(m, list[0]) == direction(m, list[1])) {
      ++stats.cut_edges;
      continue;
    }
    // The edge is (p → q) in list[0] and (q → p) in list[1].
    const EdgeUse u0 = list[0], u1 = list[1];
    const uint32_t p0 = 3 * u0.tri + u0.corner, q0 = 3 * u0.tri + (u0.corner + 1) % 3;
    const uint32_t q1 = 3 * u1.tri + u1.corner, p1 = 3 * u1.tri + (u1.corner + 1) % 3;
    parent[find(parent, p0)] = find(parent, p1);
    parent[find(parent, q0)] = find(parent, q1);
  }
  // One vertex per class of corners; the first class of each vertex keeps its id.
  stats.origin.resize(m.positions.size());
  std::iota(stats.origin.begin(), stats.origin.end(), 0u);
  stats.junction.assign(m.positions.size(), 0);
  std::vector<uint32_t> class_vertex(nc, 0xffffffffu);
  std::vector<uint8_t> vertex_taken(m.positions.size(), 0);
  for (uint32_t c = 0; c < nc; ++c) {
    const uint32_t root = find(parent, c);
    uint32_t& v = m.triangles[c / 3][c % 3];
    if (class_vertex[root] == 0xffffffffu) {
      if (!vertex_taken[v]) {
        vertex_taken[v] = 1;
        class_vertex[root] = v;
      } else {
        class_vertex[root] = static_cast<uint32_t>(m.positions.size());
        m.positions.push_back(m.positions[v]);
        stats.origin.push_back(v);
        stats.junction.push_back(1);
        stats.junction[v] = 1;
        ++stats.split_vertices;
      }
    }
    v = class_vertex[root];
  }
  return stats;
}

}  // namespace boundlod
