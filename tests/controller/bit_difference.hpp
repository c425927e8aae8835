// Bit-for-bit comparison of the controller's fixed-size factorizations with Eigen's: the
// comparison names the first entry whose bits differ, so that a failure says where Eigen's
// order of operations moved.
#pragma once

#include <bit>
#include <cstdint>
#include <string>

namespace dualcap::controller::bitwise {

inline std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

// Empty when expected and got hold the same bits; otherwise "what (i, j)" of the first entry,
// column by column, that differs.
template <class Expected, class Got>
std::string first_difference(const Expected& expected, const Got& got, const std::string& what) {
  for (int j = 0; j < expected.cols(); ++j) {
    for (int i = 0; i < expected.rows(); ++i) {
      if (bits(expected(i, j)) != bits(got(i, j))) {
        return what + " (" + std::to_string(i) + ", " + std::to_string(j) + ")";
      }
    }
  }
  return "";
}

}  // namespace dualcap::controller::bitwise
