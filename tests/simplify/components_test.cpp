// Components that vanish within the bound (issue 26): the bound still holds against the
// independent referee, components are removed whole (no crack in those that stay), and at equal
// triangles the LOD is closer to the input than with --keep-components.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>

#include "boundlod/generate.h"
#include "boundlod/measure.h"
#include "boundlod/research.h"
#include "boundlod/simplify.h"
#include "boundlod/stats.h"
#include "support/sanitizer_scale.h"

namespace boundlod {
namespace {

void append(Mesh& dst, const Mesh& src, double scale, Vec3 offset) {
  const auto base = static_cast<uint32_t>(dst.positions.size());
  for (const Vec3& p : src.positions) dst.positions.push_back(scale * p + offset);
  for (const Tri& t : src.triangles) dst.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
}

// A unit sphere with `bumps` small closed spheres (radius `r`) centred on its surface at
// Fibonacci points: separate components, half sunk into it.
Mesh bumpy_sphere(int bumps, double r) {
  Mesh m;
  append(m, make_sphere(48, 96), 1.0, {});
  const Mesh bump = make_sphere(6, 10);
  for (int k = 0; k < bumps; ++k) {
    const double z = 1 - (2.0 * k + 1) / bumps, rho = std::sqrt(1 - z * z);
    const double phi = k * std::numbers::pi * (3 - std::sqrt(5.0));
    append(m, bump, r, {rho * std::cos(phi), rho * std::sin(phi), z});
  }
  return m;
}

struct Measured {
  uint32_t triangles;
  uint32_t removed;
  double bound, measured;
};

Measured level(const char* name, const Mesh& input, const SimplifyResult& r, uint32_t triangles,
               size_t input_components) {
  const size_t steps = steps_for_triangles(r.pm, triangles);
  const Mesh lod = extract_steps(r.pm, steps);
  const double bound = bound_after(r.pm, steps);
  const uint32_t removed = components_removed(r.pm, steps);
  const size_t samples = test::referee_samples(200000);
  const HausdorffResult h = measure_hausdorff(lod, input, {.sampling = {.samples = samples}});
  std::printf("%-22s %6zu tris  removed %3u  bound %.5g  measured %.5g  (%.3f%% of diag)\n", name, lod.triangles.size(),
              removed, bound, h.hausdorff, 100 * bound / h.bbox_diagonal);
  EXPECT_LE(h.hausdorff, bound) << name << " at " << triangles;
  // Whole components only: the LOD has the others, each still closed (spheres: χ = 2 each).
  const MeshStats st = compute_stats(lod);
  EXPECT_EQ(st.components, input_components - removed) << name;
  EXPECT_EQ(st.border_edges, 0u) << name << ": a crack opened";
  EXPECT_EQ(st.euler_characteristic, 2 * static_cast<int64_t>(st.components)) << name;
  return {static_cast<uint32_t>(lod.triangles.size()), removed, bound, h.hausdorff};
}

TEST(Components, SmallBumpsVanishWithinTheBoundAndBeatKeepingThem) {
  const Mesh input = bumpy_sphere(50, 0.03);
  const auto n = static_cast<uint32_t>(input.triangles.size());
  const size_t comps = compute_stats(input).components;
  ASSERT_EQ(comps, 51u);
  const uint32_t low = n / 200;  // 0.5 %
  const SimplifyResult free = simplify_with(input, {.target_triangles = low}, {.heavy_checks = true});
  const SimplifyResult kept = simplify_with(input, {.target_triangles = low, .keep_components = true}, {});
  for (double f : {0.02, 0.005}) {
    const auto t = static_cast<uint32_t>(n * f);
    const Measured a = level("removing components", input, free, t, comps);
    EXPECT_LE(a.triangles, t) << "stuck";
    // A closed bump keeps at least 4 triangles: at most t / 4 of them can still be there.
    EXPECT_GE(a.removed, 50 - std::min(50u, t / 4));
    EXPECT_GE(a.removed, 1u);
    const Measured b = level("keeping components", input, kept, t, comps);
    EXPECT_EQ(b.removed, 0u);
    // At the triangles keeping them reaches, removing them is closer to the input.
    const Measured c = level("  same triangles", input, free, b.triangles, comps);
    EXPECT_LE(c.triangles, b.triangles);
    EXPECT_LT(c.bound, b.bound);
    EXPECT_LT(c.measured, b.measured);
  }
}

TEST(Components, BoundStaysMonotoneAndRemovalsAreWholeSteps) {
  const Mesh input = bumpy_sphere(12, 0.05);
  const SimplifyResult r = simplify(input, {.target_triangles = 60});
  ASSERT_GT(components_removed(r.pm, r.pm.collapses.size()), 0u);
  const std::vector<uint32_t> comp = triangle_components(r.pm);
  for (size_t k = 0; k < r.pm.collapses.size(); ++k) {
    if (k > 0) {
      EXPECT_GE(r.pm.collapses[k].bound, r.pm.collapses[k - 1].bound);
    }
    if (!is_removal(r.pm.collapses[k])) continue;
    // A removal takes exactly the component's triangles still alive before it.
    const Mesh before = extract_steps(r.pm, k), after = extract_steps(r.pm, k + 1);
    EXPECT_EQ(before.triangles.size() - after.triangles.size(), r.pm.triangles_after[k] - r.pm.triangles_after[k + 1]);
    EXPECT_EQ(compute_stats(before).components, compute_stats(after).components + 1);
  }
}

TEST(Components, KeepComponentsRemovesNothing) {
  const Mesh input = bumpy_sphere(12, 0.05);
  const SimplifyResult r = simplify(input, {.target_triangles = 60, .keep_components = true});
  EXPECT_EQ(components_removed(r.pm, r.pm.collapses.size()), 0u);
  EXPECT_EQ(compute_stats(r.mesh).components, 13u);
}

Scene lod_scene(const Scene& in, const SceneSimplifyResult& r) {
  Scene out = in;
  for (size_t k = 0; k < in.parts.size(); ++k) out.parts[k].mesh = r.parts[k].mesh;
  return out;
}

struct SceneLevel {
  uint32_t triangles = 0, removed = 0, parts_removed = 0;
  double bound = 0, measured = 0;
};

SceneLevel scene_level(const char* name, const Scene& scene, const Mesh& input, uint32_t target, bool keep,
                       double max_error = HUGE_VAL) {
  const SceneSimplifyResult r =
      simplify_scene(scene, {.target_triangles = target, .max_error = max_error, .keep_components = keep}, 2);
  SceneLevel out{.triangles = 0,
                 .removed = 0,
                 .parts_removed = static_cast<uint32_t>(r.parts_removed.size()),
                 .bound = r.bound,
                 .measured = 0};
  for (const SimplifyResult& p : r.parts) out.triangles += p.triangles, out.removed += p.components_removed;
  // A part that vanished has no triangles and carries the scene's bound; the others keep some.
  std::vector<uint8_t> gone(scene.parts.size(), 0);
  for (uint32_t k : r.parts_removed) gone[k] = 1;
  for (size_t k = 0; k < r.parts.size(); ++k) {
    if (gone[k]) {
      EXPECT_EQ(r.parts[k].triangles, 0u) << name;
      EXPECT_EQ(r.parts[k].bound, r.bound) << name;
    } else {
      EXPECT_GT(r.parts[k].triangles, 0u) << name;
    }
  }
  if (keep) {
    EXPECT_EQ(out.parts_removed, 0u) << name;
  }
  const Mesh lod = merge_parts(lod_scene(scene, r));
  out.measured = measure_hausdorff(lod, input, {.sampling = {.samples = test::referee_samples(400000)}}).hausdorff;
  std::printf("%-20s target %6u E %.3g: %6u tris, %3u components and %3u parts removed, bound %.5g, measured %.5g\n",
              name, target, max_error, out.triangles, out.removed, out.parts_removed, out.bound, out.measured);
  EXPECT_LE(out.measured, out.bound) << name;
  return out;
}

TEST(Components, UnevenSceneSharesItsTargetAndDropsBumps) {
  const Scene scene = make_uneven_scene();
  const Mesh input = merge_parts(scene);
  const auto n = static_cast<uint32_t>(input.triangles.size());
  std::map<std::pair<uint32_t, bool>, SceneLevel> done;  // a run once per target
  auto level = [&](const char* name, uint32_t target, bool keep) {
    auto it = done.find({target, keep});
    if (it == done.end())
      it = done.emplace(std::pair{target, keep}, scene_level(name, scene, input, target, keep)).first;
    return it->second;
  };
  for (double f : {0.02, 0.005}) {
    const auto t = static_cast<uint32_t>(n * f);
    const SceneLevel free = level("removing components", t, false);
    const SceneLevel kept = level("keeping components", t, true);
    EXPECT_EQ(kept.removed, 0u);
    EXPECT_GE(free.removed, 100u);  // of 450 bumps
    EXPECT_LE(free.triangles, kept.triangles);
    if (kept.triangles <= t) {
      ASSERT_LE(free.triangles, t);
      EXPECT_LE(free.bound, kept.bound);
    } else {
      // Keeping them cannot reach the target: removing them, at the triangles keeping reaches.
      const SceneLevel same = level("  same triangles", kept.triangles, false);
      EXPECT_LE(same.triangles, kept.triangles);
      EXPECT_LT(same.bound, kept.bound);
      EXPECT_LT(same.measured, kept.measured);
    }
  }
}

// The same scene with every bump a part of its own (bolts on a chassis): a bump can only vanish
// as a whole part, onto its sphere (part_removals.h).
TEST(Components, SmallPartsVanishOntoOtherPartsWithinTheBound) {
  const Scene scene = make_uneven_scene(300, true);
  ASSERT_EQ(scene.parts.size(), 750u);
  const Mesh input = merge_parts(scene);
  const auto n = static_cast<uint32_t>(input.triangles.size());
  std::map<std::pair<uint32_t, bool>, SceneLevel> done;  // a run once per target
  auto level = [&](const char* name, uint32_t target, bool keep) {
    auto it = done.find({target, keep});
    if (it == done.end())
      it = done.emplace(std::pair{target, keep}, scene_level(name, scene, input, target, keep)).first;
    return it->second;
  };
  for (double f : {0.02, 0.005}) {
    const auto t = static_cast<uint32_t>(n * f);
    const SceneLevel free = level("removing parts", t, false);
    const SceneLevel kept = level("keeping them", t, true);
    EXPECT_LE(free.triangles, t);
    EXPECT_GE(free.parts_removed, 100u);  // of 450 bumps
    EXPECT_GT(kept.triangles, t) << "the test needs a target keeping them cannot reach";
    // At the triangles keeping them reaches, removing parts is closer to the input.
    const SceneLevel same = level("  same triangles", kept.triangles, false);
    EXPECT_LE(same.triangles, kept.triangles);
    EXPECT_GE(same.parts_removed, 1u);
    EXPECT_LT(same.bound, kept.bound);
    EXPECT_LT(same.measured, kept.measured);
  }
}

// Under an error limit alone, parts vanish too when the bound after it (the remaining parts'
// largest plus D) is still within it: fewer triangles at the same guarantee.
TEST(Components, PartsVanishWithinAnErrorLimit) {
  const Scene scene = make_uneven_scene(120, true);
  const Mesh input = merge_parts(scene);
  const double diagonal = bbox_diagonal(input);
  for (double f : {0.02, 0.05}) {
    const double e = f * diagonal;
    const SceneLevel free = scene_level("removing parts", scene, input, 0, false, e);
    const SceneLevel kept = scene_level("keeping them", scene, input, 0, true, e);
    EXPECT_LE(free.bound, e);
    EXPECT_LE(kept.bound, e);
    EXPECT_GE(free.parts_removed, 10u);
    EXPECT_LT(free.triangles, kept.triangles);
  }
}

}  // namespace
}  // namespace boundlod
