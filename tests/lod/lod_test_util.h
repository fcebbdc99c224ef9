// Shared by the LOD tests: small generated meshes, their progressive meshes (cached: simplifying
// is the slow part), and the level as a file holds it.
#pragma once

#include <map>

#include "boundlod/generate.h"
#include "boundlod/lod.h"
#include "boundlod/simplify.h"

namespace boundlod::test {

// A wrinkled torus of 2·n² triangles and its whole progressive mesh (computed once per n).
struct Simplified {
  Mesh mesh;
  ProgressiveMesh pm;
};

inline const Simplified& simplified_torus(int n) {
  static std::map<int, Simplified> cache;
  auto it = cache.find(n);
  if (it == cache.end()) {
    Simplified s;
    s.mesh = make_wrinkled_torus(n);
    s.pm = simplify(s.mesh).pm;
    it = cache.emplace(n, std::move(s)).first;
  }
  return it->second;
}

inline const Simplified& simplified_sphere() {
  static const Simplified s = [] {
    Simplified r;
    r.mesh = make_sphere(12, 20);
    r.pm = simplify(r.mesh).pm;
    return r;
  }();
  return s;
}

inline Mesh rounded_to_float(const Mesh& m) {
  Mesh r;
  r.triangles = m.triangles;
  for (const Vec3& p : m.positions)
    r.positions.push_back({static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)});
  return r;
}

}  // namespace boundlod::test
