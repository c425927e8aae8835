// A grid of parameter values: the cartesian product of one list of values per parameter.
//
// Grid file format, one axis per line (blank lines and text after '#' are ignored):
//     controller.control.tracking_angle = 90:45:5   # start:stop:step, stop included
//     control.speed_ratio    = 1, 5, 9        # a list
//     contact.friction       = 0.1            # a single value
// NAME is a parameter of the table (dualcap sweep --list-parameters). A range runs from start
// towards stop (either direction) by |step|, and includes stop when it lies on the range
// (within 1e-9 steps). The first line varies slowest: run ids count through the product in
// row-major order of the lines.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "dualcap/sweep/parameter_table.hpp"

namespace dualcap::sweep {

struct GridAxis {
  const Parameter* parameter = nullptr;
  std::vector<double> values;
  int line = 0;  // in the grid file; 0 for grids built in code
};

struct Grid {
  std::vector<GridAxis> axes;
  [[nodiscard]] std::size_t size() const noexcept;  // product of the axes' sizes (1 if none)
};

// Throws std::invalid_argument "SOURCE:LINE: reason" for a line without '=', an unknown or
// repeated parameter, a value that is not a number or not of the parameter's kind, a range with
// a zero or non-finite step, an empty list, more than 10^8 runs, and a file without any axis.
[[nodiscard]] Grid parse_grid(std::string_view text, std::string_view source);
[[nodiscard]] Grid read_grid_file(const std::filesystem::path& file);

// The paper's 660 runs (Sec. 6.2): theta_h = 90..45 deg step 5 (10), K_h = 1..21 step 2 (11),
// V_h = 0.05..0.30 m/s step 0.05 (6), in that order.
[[nodiscard]] Grid paper_grid();

// start, start +- step, ... towards stop; values rounded to 15 significant digits so that
// 0.05 * 3 reads 0.15 in the results. Throws std::invalid_argument (no source) on a bad step.
[[nodiscard]] std::vector<double> range_values(double start, double stop, double step);

}  // namespace dualcap::sweep
