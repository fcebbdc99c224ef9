// Whole scene parts that vanish onto the rest of the scene (issue 26; docs/design.md, "Removing
// components"). The argument is the one for components, one level up: let P be the removed parts,
// P0 their input surface, S0 the input surface of the parts that stay, and b the largest bound of
// those parts' LODs (each a two-sided bound against its own input, removed components included).
// A point of the LOD is in a remaining part's LOD, within b of its input; a point of S0 is within
// b of that part's LOD; a point p of P0 is within D(P) = h(P0 → S0) of some q in S0, and q within
// b of the LOD. So the scene's LOD is within b + D(P) of the scene's input.
//
// D is certified as for components (ComponentRemovals: witness points on the other parts' input
// triangles, corner distances rounded up), with every part one "component".
#pragma once

#include <cstdint>
#include <vector>

#include "boundlod/mesh.h"

namespace boundlod::detail {

// Parts in the order they may vanish (the one of smallest certified distance to the rest first,
// each time against the parts left) and, after the first j + 1 of them, D of those j + 1.
struct PartRemovalOrder {
  std::vector<uint32_t> parts;
  std::vector<double> distance;  // non-decreasing; proven upper bounds, rounded up
};

// Empty when parts cannot vanish soundly here: fewer than two parts with triangles, or a part
// with a transform (the parts' bounds are in their own coordinates, D would be in the scene's).
// `limit`: the order stops before the first removal whose D exceeds it.
PartRemovalOrder part_removal_order(const Scene& scene, double limit);
// The same over the parts' meshes, all in one frame (identity transforms); nullptr: no triangles.
PartRemovalOrder part_removal_order(const std::vector<const Mesh*>& parts, double limit);

}  // namespace boundlod::detail
