// Whole parts vanishing in a scene's LOD chains (build_scene_lod_chains, issue 26): small parts
// go onto the big ones at the far levels, every scene level and every mix of the parts' levels a
// per-part viewer can show holds its bound against the independent referee, bounds never fall,
// the parts that stay keep closed surfaces, and at equal triangles the scene is no farther from
// its input than with every part kept.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "boundlod/generate.h"
#include "boundlod/lod.h"
#include "boundlod/measure.h"
#include "boundlod/simplify.h"
#include "boundlod/stats.h"
#include "support/sanitizer_scale.h"

namespace boundlod {
namespace {

struct Measured {
  uint64_t triangles = 0;
  uint32_t kept = 0;  // parts drawn
  double bound = 0, measured = 0;
};

// The scene with part p at chains[p].levels[pick[p]] (a vanished level draws nothing), measured
// against the whole input; its bound is the largest of the picked levels' (a union is within its
// parts' largest, and a vanished level's bound covers its input whatever the others show).
Measured measure_mix(const std::vector<LodChain>& chains, const std::vector<size_t>& pick, const Mesh& input) {
  Scene lod;
  Measured out;
  for (size_t p = 0; p < chains.size(); ++p) {
    const LodLevel& l = chains[p].levels[pick[p]];
    out.bound = std::max(out.bound, l.bound);
    out.triangles += l.triangles;
    if (l.vanished) continue;
    ++out.kept;
    lod.parts.push_back({.name = "", .material = "", .transform = Part{}.transform, .mesh = l.mesh});
  }
  out.measured =
      measure_hausdorff(merge_parts(lod), input, {.sampling = {.samples = test::referee_samples(300000)}}).hausdorff;
  return out;
}

// Per part, the level serving scene level k (the last that starts at or before it).
std::vector<size_t> at_scene_level(const std::vector<LodChain>& chains, size_t k) {
  std::vector<size_t> pick;
  for (const LodChain& c : chains) {
    size_t i = 0;
    while (i + 1 < c.levels.size() && c.levels[i + 1].scene_level <= k) ++i;
    pick.push_back(i);
  }
  return pick;
}

size_t count_scene_levels(const std::vector<LodChain>& chains) {
  uint32_t n = 0;
  for (const LodChain& c : chains) n = std::max(n, c.levels.back().scene_level + 1);
  return n;
}

struct Fixture {
  Scene scene = make_uneven_scene(40, true);  // 40 spheres and 60 bumps, each a part
  Mesh input = merge_parts(scene);
  std::vector<ProgressiveMesh> pms;
  Fixture() {
    for (const Part& p : scene.parts) pms.push_back(simplify(p.mesh, {.certify = false}).pm);  // whole continua
  }
  std::vector<LodChain> chains(bool keep) const {
    std::vector<LodPartInput> inputs;
    for (size_t p = 0; p < scene.parts.size(); ++p) inputs.push_back({.input = &scene.parts[p].mesh, .pm = &pms[p]});
    return build_scene_lod_chains(inputs, {.certify = false, .keep_components = keep});
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

TEST(SceneVanish, SmallPartsVanishAtFarLevelsWithinTheReportedBound) {
  const Fixture& f = fixture();
  const std::vector<LodChain> chains = f.chains(false);
  ASSERT_EQ(chains.size(), 100u);
  size_t vanished = 0;
  for (size_t p = 0; p < chains.size(); ++p) {
    const LodChain& c = chains[p];
    for (size_t i = 1; i < c.levels.size(); ++i) {
      EXPECT_GE(c.levels[i].bound, c.levels[i - 1].bound) << f.scene.parts[p].name << " level " << i;
      EXPECT_LT(c.levels[i].triangles, c.levels[i - 1].triangles);
      EXPECT_FALSE(c.levels[i - 1].vanished) << "only the last level may be the vanished one";
    }
    if (!c.levels.back().vanished) continue;
    ++vanished;
    EXPECT_NE(f.scene.parts[p].name.find("_bump"), std::string::npos)
        << f.scene.parts[p].name << ": the spheres are 5 apart, past any level's bound";
    EXPECT_EQ(c.levels.back().triangles, 0u);
    EXPECT_TRUE(c.levels.back().mesh.triangles.empty());
    EXPECT_GT(c.levels.back().switch_distance, c.levels[c.levels.size() - 2].switch_distance - 1e-12);
  }
  std::printf("%zu of 60 bump parts vanish\n", vanished);
  // Every bump is within 0.08 × its sphere's radius of it, far below the last level's bound.
  EXPECT_EQ(vanished, 60u);

  const size_t levels = count_scene_levels(chains);
  std::vector<const LodChain*> pointers;
  for (const LodChain& c : chains) pointers.push_back(&c);
  const std::vector<SceneLevelSummary> summary = scene_levels(pointers);
  ASSERT_EQ(summary.size(), levels);
  double previous = 0;
  for (size_t k = 0; k < levels; ++k) {
    const Measured m = measure_mix(chains, at_scene_level(chains, k), f.input);
    // The scene level's own bound (the kept parts' b + D, what file k reports) is the tight one;
    // the vanished levels' bounds (for a viewer's any mix) can only be larger.
    const double bound = summary[k].bound;
    std::printf("scene level %zu: %6llu triangles, %3u parts, bound %.5g (levels' largest %.5g), measured %.5g\n", k,
                static_cast<unsigned long long>(m.triangles), m.kept, bound, m.bound, m.measured);
    EXPECT_LE(m.measured, bound) << "scene level " << k;
    EXPECT_LE(bound, m.bound) << "scene level " << k;
    EXPECT_GE(bound, previous) << "scene level " << k;
    EXPECT_EQ(summary[k].triangles, m.triangles);
    EXPECT_EQ(summary[k].parts_kept, m.kept);
    previous = bound;
  }
  EXPECT_LE(summary.back().parts_kept, 100u - vanished);
}

// The viewer switches every part by its own sphere, so any mix of levels is on screen at once: a
// vanished part's bound must hold beside the others at their finest and at their coarsest.
TEST(SceneVanish, AVanishedPartsBoundHoldsWhateverLevelsTheOthersShow) {
  const Fixture& f = fixture();
  const std::vector<LodChain> chains = f.chains(false);
  std::vector<size_t> finest, coarsest, alternate;
  for (size_t p = 0; p < chains.size(); ++p) {
    const size_t last = chains[p].levels.size() - 1;
    const bool gone = chains[p].levels[last].vanished;
    finest.push_back(gone ? last : 0);
    coarsest.push_back(last);
    alternate.push_back(gone || p % 2 ? last : 0);
  }
  for (const auto& [name, pick] : {std::pair{"others at their input", finest}, std::pair{"all coarsest", coarsest},
                                   std::pair{"alternating", alternate}}) {
    const Measured m = measure_mix(chains, pick, f.input);
    std::printf("%s: %llu triangles, %u parts, bound %.5g, measured %.5g\n", name,
                static_cast<unsigned long long>(m.triangles), m.kept, m.bound, m.measured);
    EXPECT_LT(m.kept, chains.size()) << name;
    EXPECT_LE(m.measured, m.bound) << name;
  }
}

TEST(SceneVanish, PartsThatStayKeepClosedSurfaces) {
  const Fixture& f = fixture();
  const std::vector<LodChain> chains = f.chains(false);
  size_t checked = 0;
  for (size_t p = 0; p < chains.size(); ++p) {
    const MeshStats in = compute_stats(f.scene.parts[p].mesh);
    ASSERT_EQ(in.border_edges, 0u) << "every generated part is closed";
    for (const LodLevel& l : chains[p].levels) {
      if (l.vanished) continue;
      const MeshStats s = compute_stats(l.mesh);
      EXPECT_EQ(s.border_edges, 0u) << f.scene.parts[p].name << " level " << l.index;
      EXPECT_EQ(s.nonmanifold_edges, 0u) << f.scene.parts[p].name << " level " << l.index;
      EXPECT_EQ(s.components, in.components) << f.scene.parts[p].name << " level " << l.index;
      EXPECT_GE(l.triangles, 4u);
      ++checked;
    }
  }
  EXPECT_GT(checked, chains.size());
}

TEST(SceneVanish, AtEqualTrianglesNoFartherThanKeepingEveryPart) {
  const Fixture& f = fixture();
  const std::vector<LodChain> ours = f.chains(false), kept = f.chains(true);
  for (const LodChain& c : kept) EXPECT_FALSE(c.levels.back().vanished) << "keep_components: no part vanishes";
  std::vector<const LodChain*> pointers;
  for (const LodChain& c : ours) pointers.push_back(&c);
  const std::vector<SceneLevelSummary> summary = scene_levels(pointers);
  std::vector<Measured> mine;
  for (size_t k = 0; k < summary.size(); ++k) {
    mine.push_back(measure_mix(ours, at_scene_level(ours, k), f.input));
    mine.back().bound = summary[k].bound;
  }
  const size_t theirs_levels = count_scene_levels(kept);
  for (size_t k = 1; k < theirs_levels; ++k) {
    const Measured theirs = measure_mix(kept, at_scene_level(kept, k), f.input);
    EXPECT_LE(theirs.measured, theirs.bound) << "kept level " << k;
    // Our finest scene level with at most as many triangles.
    const auto it =
        std::find_if(mine.begin(), mine.end(), [&](const Measured& m) { return m.triangles <= theirs.triangles; });
    ASSERT_NE(it, mine.end()) << "kept level " << k;
    std::printf("kept level %zu: %6llu triangles, bound %.5g, measured %.5g; ours at %llu: bound %.5g, measured %.5g\n",
                k, static_cast<unsigned long long>(theirs.triangles), theirs.bound, theirs.measured,
                static_cast<unsigned long long>(it->triangles), it->bound, it->measured);
    EXPECT_LE(it->measured, theirs.measured) << "kept level " << k;
  }
  EXPECT_LT(mine.back().triangles, measure_mix(kept, at_scene_level(kept, theirs_levels - 1), f.input).triangles)
      << "vanishing parts reach fewer triangles than keeping them";
}

}  // namespace
}  // namespace boundlod
