// Angles in the tests: Table 2 gives them in degrees.
#pragma once

#include <numbers>

namespace dualcap::testing {

inline constexpr double kDeg = std::numbers::pi / 180.0;  // rad per degree

}  // namespace dualcap::testing
