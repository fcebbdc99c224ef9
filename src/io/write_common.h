// boundlod — helpers shared by the writers (internal).
#pragma once

#include <cmath>
#include <limits>

#include "boundlod/mesh.h"

namespace boundlod::detail {

inline bool is_identity(const std::array<double, 16>& m) {
  for (int i = 0; i < 16; ++i)
    if (m[static_cast<size_t>(i)] != (i % 5 == 0 ? 1.0 : 0.0)) return false;
  return true;
}

// OBJ and PLY have no transforms, so a part's transform is baked into what is written.
inline Vec3 to_scene(const std::array<double, 16>& m, const Vec3& p) {
  return {m[0] * p.x + m[4] * p.y + m[8] * p.z + m[12], m[1] * p.x + m[5] * p.y + m[9] * p.z + m[13],
          m[2] * p.x + m[6] * p.y + m[10] * p.z + m[14]};
}

struct FloatPoint {
  float x, y, z;
};

// The float32 a position is written as, and how far that moves it (accumulated into `max_rounding`).
inline FloatPoint round_to_float(const Vec3& p, double& max_rounding) {
  FloatPoint f{static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)};
  // The differences are exact (Sterbenz); the squares, sums and root round by under 3 ulps.
  const double d = (1 + 8 * std::numeric_limits<double>::epsilon()) * length(Vec3{p.x - f.x, p.y - f.y, p.z - f.z});
  if (d > max_rounding) max_rounding = d;
  return f;
}

}  // namespace boundlod::detail
