// Printing a bound as text without understating it.
#pragma once

#include <string>

namespace boundlod::cli {

// x with `digits` significant digits (%g style), rounded up: the printed number is never below x,
// so a bound read off the terminal still holds (round-to-nearest could print up to half a unit
// in the last digit less). Non-finite or non-positive values print as %g does.
std::string rounded_up(double x, int digits = 6);

}  // namespace boundlod::cli
