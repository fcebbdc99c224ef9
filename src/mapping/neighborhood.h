// The edge neighbourhood of one collapse (paper Figure 4, Definition A.9), gathered from the
// connectivity into small local arrays that the mapping steps work on.
//
// Local vertex numbering: 0 = a (kept), 1 = b (removed), 2 + i = ring[i], the boundary polygon of
// the neighbourhood in ccw order. The generated vertex g has no local number; new triangle i is
// (g, ring[i], ring[i+1]).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "mesh/connectivity.h"

namespace boundlod {

struct EdgeNeighborhood {
  uint32_t a = 0, b = 0;  // global vertex ids; h runs a → b
  std::vector<uint32_t> ring;  // global ids of the boundary polygon, ccw
  // Old triangles (those touching a or b) as local vertex numbers, with their global ids.
  std::vector<std::array<int, 3>> old_tris;
  std::vector<uint32_t> old_tri_ids;
  // New triangle i = (g, ring[i], ring[i+1]) takes the global id of the old triangle that held
  // the same polygon edge (the connectivity keeps that slot alive through the collapse).
  std::vector<uint32_t> new_tri_ids;
  // Old triangles of a's fan and of b's fan (indices into old_tris), for the angle sums of §4.3.
  std::vector<int> fan_a, fan_b;

  int ring_size() const { return static_cast<int>(ring.size()); }
  uint32_t global(int local) const { return local == 0 ? a : (local == 1 ? b : ring[local - 2]); }
};

// Gathers the neighbourhood of the interior edge h (both ends interior vertices). Returns false
// if the configuration is not a simple closed ring (which the link condition normally excludes).
bool gather_interior_neighborhood(const Connectivity& c, uint32_t h, EdgeNeighborhood& out);

}  // namespace boundlod
