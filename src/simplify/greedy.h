// The greedy loop of §3.1 with the lazy evaluation of §7.1 (internal): it records the progressive
// mesh; simplify() (src/simplify/stored_level.cpp) then picks and extracts the LOD.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "boundlod/research.h"
#include "boundlod/simplify.h"

namespace boundlod::detail {

struct GreedyOptions {
  SimplifyOptions user{};  // its max_error / max_texture_error are the loop's limits as given
  ResearchOptions research{};
  // With UVs: how far storing may move any corner's UV. The texture bound then grows by L times
  // as much (L = SimplifyResult::uv_lipschitz), so that much of max_texture_error is kept free
  // for it. L is known only inside, hence a distance here.
  double uv_rounding = 0;
  // Per input vertex (empty: none): never collapsed, as the junctions are. The chunk pipeline
  // locks the vertices a chunk shares with its neighbours so their meshes still join there
  // (src/chunk/chunk_task.h, docs/chunks.md).
  std::vector<uint8_t> locked{};
  // Error limits below user.max_error, ascending (Order::Bound only; ignored otherwise): the loop
  // stops at each and asks go_on, given the progressive mesh so far, whether to run on to the
  // next (and at last to max_error). The collapses are those of one run to the limit it ends at.
  std::vector<double> stages{};
  std::function<bool(const ProgressiveMesh&)> go_on{};
};

// Fills pm, stop, evaluations, collapses, uv_lipschitz, and (for the whole run) triangles, bound
// = mapping_bound and texture_bound without any rounding; mesh and steps are left empty.
SimplifyResult run_greedy(const Mesh& input, const GreedyOptions& options);
// simplify() with these greedy options (research settings, locked vertices): the loop, then the
// LOD picked and bounded as stored (src/simplify/stored_level.cpp).
SimplifyResult simplify_greedy(const Mesh& mesh, GreedyOptions greedy);
// The LOD fields of r (steps, triangles, bounds, mesh, components removed) from a level of r.pm.
void take_level(SimplifyResult& r, Level level);

}  // namespace boundlod::detail
