// Rebuilding any level of the progressive mesh (§3.1, Hoppe's progressive meshes): replaying the
// first k collapses is a union of vertex ids plus a filter of the triangles whose corners merged,
// linear in the size of the base mesh plus k.
#include <algorithm>
#include <map>

#include "boundlod/simplify.h"

namespace boundlod {
namespace {
constexpr uint32_t kUnset = 0xffffffffu;
}  // namespace

size_t steps_for_triangles(const ProgressiveMesh& pm, uint32_t triangles) {
  // triangles_after is non-increasing: the first k with triangles_after[k] <= target.
  const auto& t = pm.triangles_after;
  auto it = std::partition_point(t.begin(), t.end(), [triangles](uint32_t n) { return n > triangles; });
  return it == t.end() ? t.size() - 1 : static_cast<size_t>(it - t.begin());
}

double bound_after(const ProgressiveMesh& pm, size_t steps) {
  steps = std::min(steps, pm.collapses.size());  // past the end: the last mesh's bound
  return steps == 0 ? 0.0 : pm.collapses[steps - 1].bound;
}

Mesh extract_steps(const ProgressiveMesh& pm, size_t steps) {
  steps = std::min(steps, pm.collapses.size());
  const Mesh& base = pm.base;
  std::vector<uint32_t> parent(base.positions.size());
  std::vector<Vec3> pos = base.positions;
  // §6: a vertex that was kept by a collapse has the UV the mapping gave it; every other vertex
  // keeps its corners' own UVs (seam vertices are never collapsed, so nothing merged into them).
  std::vector<Vec2> uv(base.has_uvs() ? base.positions.size() : 0);
  std::vector<uint8_t> moved(uv.size(), 0);
  for (uint32_t v = 0; v < parent.size(); ++v) parent[v] = v;
  for (size_t k = 0; k < steps; ++k) {
    const CollapseRecord& c = pm.collapses[k];
    parent[c.removed] = c.kept;
    pos[c.kept] = c.position;
    if (!uv.empty()) uv[c.kept] = c.uv, moved[c.kept] = 1;
  }
  // Resolve chains with path halving: each vertex ends at the survivor it merged into.
  // Locked junction copies never move, so mapping them to their origin re-welds the pieces.
  const auto& origin = pm.vertex_origin;
  auto find = [&parent, &origin](uint32_t v) {
    while (parent[v] != v) {
      parent[v] = parent[parent[v]];
      v = parent[v];
    }
    return origin.empty() ? v : origin[v];
  };
  Mesh out;
  std::vector<uint32_t> remap(base.positions.size(), kUnset);
  std::map<std::pair<double, double>, uint32_t> uv_index;  // shared UV values, in first-use order
  for (size_t ti = 0; ti < base.triangles.size(); ++ti) {
    const Tri& t = base.triangles[ti];
    Tri r{find(t[0]), find(t[1]), find(t[2])};
    if (r[0] == r[1] || r[1] == r[2] || r[0] == r[2]) continue;  // the collapsed edge's triangles
    if (!uv.empty()) {
      Tri ut;
      for (int k = 0; k < 3; ++k) {
        Vec2 value = moved[r[k]] ? uv[r[k]] : base.uvs[base.uv_triangles[ti][k]];
        auto [it, fresh] = uv_index.emplace(std::make_pair(value.x, value.y), static_cast<uint32_t>(out.uvs.size()));
        if (fresh) out.uvs.push_back(value);
        ut[k] = it->second;
      }
      out.uv_triangles.push_back(ut);
    }
    for (uint32_t& v : r) {
      if (remap[v] == kUnset) {
        remap[v] = static_cast<uint32_t>(out.positions.size());
        out.positions.push_back(pos[v]);
      }
      v = remap[v];
    }
    out.triangles.push_back(r);
  }
  return out;
}

Mesh extract_lod(const ProgressiveMesh& pm, uint32_t triangles) {
  return extract_steps(pm, steps_for_triangles(pm, triangles));
}

}  // namespace boundlod
