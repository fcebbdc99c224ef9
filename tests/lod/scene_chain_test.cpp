// A scene's LOD chains share each level's triangle target across the parts in one bound order
// (build_scene_lod_chains, issue 26): the scene levels reach their targets, every level holds its
// bound against the independent referee, and at equal (or fewer) triangles the scene is no
// farther from the input than with every part halving alone.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <limits>
#include <vector>

#include "boundlod/generate.h"
#include "boundlod/lod.h"
#include "boundlod/measure.h"
#include "boundlod/simplify.h"
#include "support/sanitizer_scale.h"

namespace boundlod {
namespace {

struct SceneLevel {
  uint64_t triangles = 0;
  double bound = 0, measured = 0;
};

// Scene level k as write_lod_levels stores it: every part's level serving k (LodLevel::
// scene_level), or level k of a per-part chain (its last one when it has fewer).
SceneLevel scene_level(const std::vector<LodChain>& chains, const Mesh& input, size_t k, bool by_scene_level) {
  Scene lod;
  SceneLevel out;
  for (const LodChain& c : chains) {
    size_t i = std::min(k, c.levels.size() - 1);
    if (by_scene_level) {
      i = 0;
      while (i + 1 < c.levels.size() && c.levels[i + 1].scene_level <= k) ++i;
    }
    out.triangles += c.levels[i].triangles;
    out.bound = std::max(out.bound, c.levels[i].bound);  // a union is within its parts' largest
    lod.parts.push_back({.name = "", .material = "", .transform = Part{}.transform, .mesh = c.levels[i].mesh});
  }
  out.measured =
      measure_hausdorff(merge_parts(lod), input, {.sampling = {.samples = test::referee_samples(300000)}}).hausdorff;
  return out;
}

TEST(SceneChains, SharedTargetsReachTheSceneHalvingAndBeatPerPartChains) {
  const Scene scene = make_uneven_scene(60);
  const Mesh input = merge_parts(scene);
  std::vector<ProgressiveMesh> pms;
  for (const Part& p : scene.parts) pms.push_back(simplify(p.mesh, {.certify = false}).pm);  // whole continua
  // Every part kept: the shared target against per-part halving alone (parts that vanish:
  // scene_vanish_test.cpp).
  const LodOptions lo{
      .max_bound_relative = std::numeric_limits<double>::infinity(), .certify = false, .keep_components = true};
  std::vector<LodPartInput> inputs;
  std::vector<LodChain> per_part;
  for (size_t p = 0; p < scene.parts.size(); ++p) {
    inputs.push_back({.input = &scene.parts[p].mesh, .pm = &pms[p]});
    per_part.push_back(build_lod_chain(scene.parts[p].mesh, pms[p], lo));
  }
  const std::vector<LodChain> shared = build_scene_lod_chains(inputs, lo);
  ASSERT_EQ(shared.size(), scene.parts.size());

  uint32_t levels = 0;  // the scene's
  for (const LodChain& c : shared) {
    for (size_t i = 1; i < c.levels.size(); ++i) {
      EXPECT_LT(c.levels[i].triangles, c.levels[i - 1].triangles);
      EXPECT_GT(c.levels[i].scene_level, c.levels[i - 1].scene_level);
    }
    levels = std::max(levels, c.levels.back().scene_level + 1);
  }
  ASSERT_GE(levels, 5u) << "the scene's halving stopped early";
  std::vector<SceneLevel> ours;
  uint64_t target = input.triangles.size();
  for (size_t k = 0; k < levels; ++k) {
    ours.push_back(scene_level(shared, input, k, true));
    std::printf("shared   level %zu: %6llu triangles (target %6llu), bound %.5g, measured %.5g\n", k,
                static_cast<unsigned long long>(ours[k].triangles), static_cast<unsigned long long>(target),
                ours[k].bound, ours[k].measured);
    if (k + 1 < levels) {
      EXPECT_LE(ours[k].triangles, target) << "level " << k;
    } else if (ours[k].triangles > target) {
      // Only the last level may miss its target, and only where every continuum ends.
      uint64_t floor = 0;
      for (const ProgressiveMesh& pm : pms) floor += pm.triangles_after.back();
      EXPECT_EQ(ours[k].triangles, floor);
    }
    EXPECT_LE(ours[k].measured, ours[k].bound) << "level " << k;
    if (k > 0) {
      EXPECT_LT(ours[k].triangles, ours[k - 1].triangles);
    }
    target = (target + 1) / 2;
  }
  size_t per_part_levels = 0;
  for (const LodChain& c : per_part) per_part_levels = std::max(per_part_levels, c.levels.size());
  ASSERT_GE(per_part_levels, 3u);
  for (size_t k = 1; k < per_part_levels; ++k) {
    const SceneLevel theirs = scene_level(per_part, input, k, false);
    EXPECT_LE(theirs.measured, theirs.bound) << "per-part level " << k;
    // Our finest scene level with at most as many triangles.
    const auto it =
        std::find_if(ours.begin(), ours.end(), [&](const SceneLevel& l) { return l.triangles <= theirs.triangles; });
    ASSERT_NE(it, ours.end()) << "no shared level as small as per-part level " << k;
    std::printf("per-part level %zu: %6llu triangles, bound %.5g, measured %.5g; shared at %llu: measured %.5g\n", k,
                static_cast<unsigned long long>(theirs.triangles), theirs.bound, theirs.measured,
                static_cast<unsigned long long>(it->triangles), it->measured);
    EXPECT_LE(it->measured, theirs.measured) << "per-part level " << k;
  }
}

}  // namespace
}  // namespace boundlod
