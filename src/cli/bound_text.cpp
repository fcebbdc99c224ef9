#include "cli/bound_text.h"

#include <cmath>
#include <cstdlib>

#include <fmt/format.h>

namespace boundlod::cli {

std::string rounded_up(double x, int digits) {
  std::string s = fmt::format("{:.{}g}", x, digits);
  if (!std::isfinite(x) || !(x > 0)) return s;
  // One unit in the last printed digit, from the decimal exponent of the rounded value.
  for (int guard = 0; guard < 4 && std::strtod(s.c_str(), nullptr) < x; ++guard) {
    const double shown = std::strtod(s.c_str(), nullptr);
    const double unit = std::pow(10.0, std::floor(std::log10(shown)) - (digits - 1));
    s = fmt::format("{:.{}g}", shown + unit, digits);
  }
  return s;
}

}  // namespace boundlod::cli
