// A bound printed as text is never below the bound (src/cli/bound_text.h), against a plain
// decimal check of every case.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "cli/bound_text.h"
#include "geom/test_rng.h"

namespace boundlod {
namespace {

// Significant digits of a %g string (its mantissa without sign, point, leading zeros, exponent).
int significant_digits(const std::string& s) {
  std::string m = s.substr(0, s.find_first_of("eE"));
  std::string d;
  for (char c : m)
    if (c >= '0' && c <= '9') d += c;
  const size_t first = d.find_first_not_of('0');
  return first == std::string::npos ? 0 : static_cast<int>(d.size() - first);
}

TEST(BoundText, NeverBelowAndOneLastDigitAtMostAbove) {
  geom::test::Rng rng(5);
  for (int trial = 0; trial < 20000; ++trial) {
    const int digits = rng.integer(2, 8);
    const double x = std::pow(10.0, rng.uniform(-30, 30)) * rng.uniform(1, 10);
    const std::string s = cli::rounded_up(x, digits);
    const double shown = std::strtod(s.c_str(), nullptr);
    ASSERT_GE(shown, x) << s << " for " << x;
    ASSERT_LE(significant_digits(s), digits) << s;
    // The next decimal down at that many digits is below x: it is the smallest such text.
    const double unit = std::pow(10.0, std::floor(std::log10(shown)) - (digits - 1));
    ASSERT_LT(shown - unit, x * (1 + 1e-15)) << s << " for " << x;
  }
  // Exactly representable values print as themselves; zero and non-finite as %g does.
  EXPECT_EQ(cli::rounded_up(0.5), "0.5");
  EXPECT_EQ(cli::rounded_up(0), "0");
  EXPECT_EQ(cli::rounded_up(0.009480970615849899), "0.00948098");
  EXPECT_EQ(cli::rounded_up(HUGE_VAL), "inf");
}

}  // namespace
}  // namespace boundlod
