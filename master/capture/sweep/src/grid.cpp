#include "dualcap/sweep/grid.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "dualcap/sweep/design.hpp"
#include "design_lines.hpp"
#include "text.hpp"

namespace dualcap::sweep {
std::size_t Grid::size() const noexcept {
  std::size_t n = 1;
  for (const GridAxis& axis : axes) n *= axis.values.size();
  return n;
}

std::vector<double> range_values(double start, double stop, double step) {
  if (!std::isfinite(start) || !std::isfinite(stop) || !std::isfinite(step) || step == 0.0) {
    throw std::invalid_argument("range " + text::number(start) + ":" + text::number(stop) + ":" +
                                text::number(step) + " needs finite numbers and a step != 0");
  }
  const double span = std::abs(stop - start);
  const double magnitude = std::abs(step);
  const double count = std::floor(span / magnitude + 1e-9);
  if (count + 1.0 > static_cast<double>(kMaxRuns)) {
    throw std::invalid_argument("range " + text::number(start) + ":" + text::number(stop) + ":" +
                                text::number(step) + " has more than 10^8 values");
  }
  const double direction = stop >= start ? 1.0 : -1.0;
  std::vector<double> values;
  values.reserve(static_cast<std::size_t>(count) + 1);
  for (std::size_t k = 0; k <= static_cast<std::size_t>(count); ++k) {
    // Each value from its index, not by accumulation, then rounded through 15 digits: the
    // decimal a reader typed (0.15, not 0.15000000000000002).
    const double exact = start + direction * magnitude * static_cast<double>(k);
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.15g", exact);
    values.push_back(std::strtod(buffer, nullptr));
  }
  return values;
}

Grid parse_grid(std::string_view content, std::string_view source) {
  Grid grid;
  for (const DesignLine& line : design_lines(content, source, "NAME = VALUES")) {
    const int line_number = line.number;
    const std::string_view values = line.value;
    GridAxis axis{line.parameter, {}, line_number};
    try {
      const Parameter& parameter = *axis.parameter;
      if (values.find(':') != std::string_view::npos) {
        const auto parts = text::split(values, ':');
        if (parts.size() != 3) throw std::invalid_argument("a range is start:stop:step, got \"" + std::string(values) + "\"");
        axis.values = range_values(parse_value(parameter, parts[0]), parse_value(parameter, parts[1]),
                                   parse_value(parameter, parts[2]));
        for (double v : axis.values) check_kind(parameter, v);
      } else {
        if (values.empty()) throw std::invalid_argument("no values for " + parameter.name);
        for (std::string_view word : text::split(values, ',')) axis.values.push_back(parse_value(parameter, word));
      }
    } catch (const std::invalid_argument& e) {
      text::fail_at(source, line_number, e.what());
    }
    grid.axes.push_back(std::move(axis));
    if (grid.size() > kMaxRuns) text::fail_at(source, line_number, "the grid has more than 10^8 runs");
  }
  if (grid.axes.empty()) throw std::invalid_argument(std::string(source) + ": no NAME = VALUES line");
  return grid;
}

Grid read_grid_file(const std::filesystem::path& file) {
  return parse_grid(text::read_file(file), file.string());
}

Grid paper_grid() {
  const ParameterTable& table = parameter_table();
  Grid grid;
  grid.axes.push_back({&table.at("controller.control.tracking_angle"), range_values(90.0, 45.0, 5.0), 0});
  grid.axes.push_back({&table.at("controller.control.speed_ratio"), range_values(1.0, 21.0, 2.0), 0});
  grid.axes.push_back({&table.at("V_h"), range_values(0.05, 0.30, 0.05), 0});
  return grid;
}

}  // namespace dualcap::sweep
