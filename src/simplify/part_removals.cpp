#include "simplify/part_removals.h"

#include <algorithm>

#include "simplify/components.h"

namespace boundlod::detail {
namespace {

bool is_identity(const std::array<double, 16>& m) {
  for (int i = 0; i < 16; ++i)
    if (m[i] != (i % 5 == 0 ? 1.0 : 0.0)) return false;
  return true;
}

}  // namespace

PartRemovalOrder part_removal_order(const Scene& scene, double limit) {
  std::vector<const Mesh*> meshes;
  for (const Part& part : scene.parts) {
    if (!is_identity(part.transform)) return {};
    meshes.push_back(&part.mesh);
  }
  return part_removal_order(meshes, limit);
}

PartRemovalOrder part_removal_order(const std::vector<const Mesh*>& parts, double limit) {
  PartRemovalOrder order;
  // Fewer than two parts with triangles: nothing to remove, and no copy of a large single part
  // (the end of `boundlod pm`'s peak, docs/memory.md).
  if (std::count_if(parts.begin(), parts.end(), [](const Mesh* m) { return m && !m->triangles.empty(); }) < 2)
    return order;
  std::vector<Vec3> positions;
  std::vector<Tri> triangles;
  std::vector<uint32_t> label, part_of;  // per triangle: its part's label; per label: the part
  for (size_t k = 0; k < parts.size(); ++k) {
    if (!parts[k]) continue;
    const Mesh& m = *parts[k];
    const auto base = static_cast<uint32_t>(positions.size());
    const size_t before = triangles.size();
    positions.insert(positions.end(), m.positions.begin(), m.positions.end());
    for (const Tri& t : m.triangles) {
      // The surface the parts' bounds are proven for is the split mesh's (mesh/split.h): without
      // the triangles with a repeated corner, so neither side of D counts them either.
      if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
      triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
      label.push_back(static_cast<uint32_t>(part_of.size()));
    }
    if (triangles.size() == before) continue;  // nothing to remove, and no surface to witness on
    part_of.push_back(static_cast<uint32_t>(k));
  }
  if (part_of.size() < 2) return {};
  ComponentRemovals removals(positions, triangles, std::move(label));
  while (removals.any_candidate()) {
    const uint32_t c = removals.best_candidate().first;
    if (removals.trial(c) > limit) break;
    order.distance.push_back(removals.remove(c));
    order.parts.push_back(part_of[c]);
  }
  return order;
}

}  // namespace boundlod::detail
