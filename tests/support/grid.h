// The triangles of an n × n grid of quads over (n + 1)² vertices numbered row by row (j · (n + 1)
// + i), two per quad: the tests' flat and wavy sheets differ only in their vertices.
#pragma once

#include <cstdint>

#include "boundlod/mesh.h"

namespace boundlod::test {

inline void add_grid_triangles(Mesh& m, int n) {
  auto id = [n](int i, int j) { return static_cast<uint32_t>(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
}

}  // namespace boundlod::test
