// One bound order over several progressive meshes (a scene's parts): a triangle target for the
// whole scene is met at the smallest bound the parts' steps reach, every part taking its steps
// within that bound (issue 26; docs/design.md, "Removing components"). Used by simplify_scene and
// by the scene chains of `lod` (build_scene_lod_chains).
#pragma once

#include <cstdint>
#include <vector>

#include "boundlod/simplify.h"
#include "simplify/part_removals.h"

namespace boundlod::detail {

// Steps of pm's continuum whose bound is at most b (bounds never decrease along it).
size_t steps_within(const ProgressiveMesh& pm, double b);

// The smallest bound b, among those the parts' steps reach (and 0), at which every part p taking
// min(steps_within(*pms[p], b), caps[p]) steps leaves at most `target` triangles in all (else the
// largest such b: the scene's closest approach). Per part: those steps. `caps` empty: no caps.
std::vector<size_t> shared_target_steps(const std::vector<const ProgressiveMesh*>& pms, const std::vector<size_t>& caps,
                                        uint64_t target);

struct SharedSteps {
  std::vector<size_t> steps;  // per part (0 for a part that vanishes)
  size_t parts_removed = 0;   // the first this many parts of the removal order vanish
};

// As shared_target_steps, also trying each prefix of `removals`: with its first j parts gone, the
// smallest b at which the others reach the target costs b + D_j (part_removals.h); the cheapest of
// those that reach it wins (none reaches it: shared_target_steps's closest approach, no removal).
// `removed_before`: the first this many parts of the order are gone already (a chain's coarser
// level keeps the finer level's removals), so parts_removed is at least that.
SharedSteps shared_target_with_removals(const std::vector<const ProgressiveMesh*>& pms, const std::vector<size_t>& caps,
                                        uint64_t target, const PartRemovalOrder& removals, size_t removed_before = 0);

}  // namespace boundlod::detail
