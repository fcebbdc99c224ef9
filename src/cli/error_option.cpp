#include "cli/error_option.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "boundlod/error.h"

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

// Such a vertex lies in the bbox grown by `limit`, and rounding a coordinate x to float32 moves it
// by at most 2^-24·|x| (plus half the smallest subnormal float, for tiny coordinates).
double float32_rounding_reserve(const Mesh& mesh, double limit) {
  if (!std::isfinite(limit) || mesh.positions.empty()) return 0;
  double sum = 0;
  for (int i = 0; i < 3; ++i) {
    double m = 0;
    for (const Vec3& p : mesh.positions) m = std::max(m, std::fabs(p[i]));
    const double axis = std::ldexp(m + limit, -24) + 1e-45;
    sum += axis * axis;
  }
  return (1 + 1e-12) * std::sqrt(sum);
}

}  // namespace boundlod::cli
