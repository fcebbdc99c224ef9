#include "cli/error_option.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "boundlod/error.h"
#include "io/write_common.h"

namespace boundlod::cli {

ErrorSpec parse_error_spec(const std::string& text, const char* option) {
  const bool percent = !text.empty() && text.back() == '%';
  const std::string number = percent ? text.substr(0, text.size() - 1) : text;
  size_t used = 0;
  double v = -1;
  try {
    v = std::stod(number, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != number.size() || !(v >= 0) || !std::isfinite(v))
    throw UsageError(std::string(option) + " expects a non-negative number or a percentage like 0.5%, not '" + text +
                     "'");
  return {v, percent};
}

// Rounding a coordinate x to float32 moves it by at most 2^-24·|x| (plus half the smallest
// subnormal float, for tiny coordinates).
double float32_reserve(Vec3 largest_abs) {
  double sum = 0;
  for (int i = 0; i < 3; ++i) {
    const double axis = std::ldexp(largest_abs[i], -24) + 1e-45;
    sum += axis * axis;
  }
  return (1 + 1e-12) * std::sqrt(sum);
}

// Such a vertex lies in the bbox grown by `limit`.
double float32_rounding_reserve(const Mesh& mesh, double limit) {
  if (!std::isfinite(limit) || mesh.positions.empty()) return 0;
  Vec3 largest;
  for (int i = 0; i < 3; ++i) {
    double m = 0;
    for (const Vec3& p : mesh.positions) m = std::max(m, std::fabs(p[i]));
    largest[i] = m + limit;
  }
  return float32_reserve(largest);
}

// An LOD vertex is within limit / stretch of the part's bbox in the part's coordinates, and the
// evaluation error grows with each |coordinate|, so the far corner of that box bounds it.
double baked_rounding_reserve(const Mesh& part_mesh, const std::array<double, 16>& transform, double stretch,
                              double limit) {
  if (!std::isfinite(limit) || part_mesh.positions.empty()) return 0;
  Mesh scene;
  Vec3 corner;
  for (const Vec3& p : part_mesh.positions) {
    scene.positions.push_back(detail::to_scene(transform, p));
    for (int i = 0; i < 3; ++i) corner[i] = std::max(corner[i], std::fabs(p[i]));
  }
  // A zero stretch maps everything to one point: the linear terms are exactly 0 wherever the LOD is.
  const double grow = stretch > 0 ? (1 + 1e-12) * limit / stretch : 0;
  for (int i = 0; i < 3; ++i) corner[i] += grow;
  const double sum = float32_rounding_reserve(scene, limit) + detail::to_scene_error(transform, corner);
  return std::nextafter(sum, HUGE_VAL);
}

}  // namespace boundlod::cli
