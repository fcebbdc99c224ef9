// extract_file_level: `boundlod extract`'s level of every part of a .blpm (include/boundlod/pm_file.h).
#include <algorithm>

#include "boundlod/io.h"
#include "boundlod/pm_file.h"
#include "boundlod/stats.h"
#include "geom/round_up.h"
#include "mesh/float32.h"
#include "simplify/part_removals.h"
#include "simplify/shared_target.h"

namespace boundlod {
namespace {

// The base mesh as the file shows it: OBJ and PLY bake the transform into the positions.
double scene_diagonal(const PmPart& p) {
  Mesh m;
  m.triangles = p.pm.base.triangles;
  for (const Vec3& q : p.pm.base.positions) m.positions.push_back(apply_transform(p.transform, q));
  return bbox_diagonal(m);
}

LevelOptions level_options(const PmPart& p, const FileLevelOptions& o, uint64_t total, size_t parts) {
  LevelOptions level{.bake = p.transform};
  if (o.target_triangles > 0) {
    // Several parts share the budget in proportion to their size (rounded up: none gets 0).
    const uint64_t n = p.pm.triangles_after.front();
    level.target_triangles = parts == 1 || total == 0
                                 ? o.target_triangles
                                 : static_cast<uint32_t>((uint64_t{o.target_triangles} * n + total - 1) / total);
  }
  level.max_error = o.max_error;
  level.certify = o.certify;
  if (o.max_error_of_diagonal < std::numeric_limits<double>::infinity())
    level.max_error = std::min(level.max_error, o.max_error_of_diagonal * scene_diagonal(p));
  return level;
}

// A target shared as simplify_scene shares it (shared_target.h): one bound order over the parts'
// continua, a prefix of the file's part removals vanishing where that is cheaper. The level is
// then within b + D of the input, b the largest bound of the kept parts as stored (part_removals.h).
// One part's level into the file's: its mesh as a part, its bounds into the largest.
void add_part_level(FileLevel& out, const PmPart& p, Level level) {
  out.bound = std::max(out.bound, level.bound);
  out.mapping_bound = std::max(out.mapping_bound, with_rounding(level.mapping_bound, level.rounding));
  out.certified_bound = std::max(out.certified_bound, level.certified_bound);
  out.triangles += level.triangles;
  Part part{.name = p.name, .material = p.material, .transform = p.transform, .mesh = std::move(level.mesh)};
  out.scene.parts.push_back(std::move(part));
}

FileLevel shared_file_level(const PmFile& file, uint32_t target) {
  std::vector<const ProgressiveMesh*> pms;
  std::vector<size_t> caps;
  detail::PartRemovalOrder order;
  for (const PmPart& p : file.parts) pms.push_back(&p.pm), caps.push_back(p.pm.collapses.size());
  for (const PmPartRemoval& r : file.part_removals) order.parts.push_back(r.part), order.distance.push_back(r.distance);
  const detail::SharedSteps chosen = detail::shared_target_with_removals(pms, caps, target, order);
  std::vector<uint8_t> gone(file.parts.size(), 0);
  for (size_t j = 0; j < chosen.parts_removed; ++j) gone[order.parts[j]] = 1;
  FileLevel out;
  out.parts_removed = chosen.parts_removed;
  for (size_t k = 0; k < file.parts.size(); ++k) {
    const PmPart& p = file.parts[k];
    out.input_triangles += p.pm.triangles_after.front();
    if (gone[k]) continue;
    add_part_level(out, p, level_at(p.pm, chosen.steps[k], {.bake = p.transform}));
  }
  if (chosen.parts_removed == 0) return out;
  const double d = order.distance[chosen.parts_removed - 1];
  out.bound = geom::add_up(out.bound, d);
  out.mapping_bound = geom::add_up(out.mapping_bound, d);
  out.certified_bound = geom::add_up(out.certified_bound, d);
  return out;
}

}  // namespace

std::vector<PmPartRemoval> part_removal_order(const Scene& scene) {
  const detail::PartRemovalOrder order = detail::part_removal_order(scene, std::numeric_limits<double>::infinity());
  std::vector<PmPartRemoval> out;
  for (size_t j = 0; j < order.parts.size(); ++j)
    out.push_back({.part = order.parts[j], .distance = order.distance[j]});
  return out;
}

FileLevel extract_file_level(const PmFile& file, const FileLevelOptions& options) {
  bool identity = true;  // D is in the parts' frame (write_pm_file and the reader insist on it too)
  for (const PmPart& p : file.parts) identity = identity && detail::is_identity(p.transform);
  const bool no_limit = !(options.max_error < std::numeric_limits<double>::infinity()) &&
                        !(options.max_error_of_diagonal < std::numeric_limits<double>::infinity());
  if (!file.part_removals.empty() && identity && options.target_triangles > 0 && no_limit)
    return shared_file_level(file, options.target_triangles);
  FileLevel out;
  for (const PmPart& p : file.parts) out.input_triangles += p.pm.triangles_after.front();
  for (const PmPart& p : file.parts) {
    const LevelOptions lo = level_options(p, options, out.input_triangles, file.parts.size());
    Level level = extract_level(p.pm, lo);
    out.over_limit = out.over_limit || level.bound > lo.max_error;
    add_part_level(out, p, std::move(level));
  }
  return out;
}

}  // namespace boundlod
