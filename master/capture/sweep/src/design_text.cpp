#include "dualcap/sweep/design_text.hpp"

#include <charconv>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "dualcap/sweep/monte_carlo.hpp"
#include "text.hpp"

namespace dualcap::sweep {
namespace {

using Parts = std::span<const std::string_view>;

// "runs = 8" -> 8, the key checked.
std::uint64_t counted(std::string_view part, std::string_view key) {
  const auto sides = text::split(part, '=');
  std::uint64_t value = 0;
  if (sides.size() == 2 && sides[0] == key) {
    const auto [end, error] = std::from_chars(sides[1].data(), sides[1].data() + sides[1].size(), value);
    if (error == std::errc() && end == sides[1].data() + sides[1].size() && !sides[1].empty()) return value;
  }
  throw std::invalid_argument("expected \"" + std::string(key) + " = N\", got \"" + std::string(part) + "\"");
}

// The parts as the lines of a grid or distribution file.
std::string as_lines(Parts parts) {
  std::string lines;
  for (std::string_view p : parts) (lines += p) += '\n';
  return lines;
}

GridDesign grid_of(Parts axes) { return GridDesign(axes.empty() ? Grid{} : parse_grid(as_lines(axes), "design")); }

// "monte-carlo; runs = N; seed = S; NAME = KIND A B; ...": parts after "monte-carlo".
struct Draws {
  std::size_t runs = 0;
  std::uint64_t seed = 0;
  std::vector<Distribution> distributions;
};

Draws draws_of(Parts parts) {
  if (parts.size() < 3) throw std::invalid_argument("a Monte Carlo design has runs, seed and distributions");
  return {counted(parts[0], "runs"), counted(parts[1], "seed"), parse_distributions(as_lines(parts.subspan(2)), "design")};
}

std::unique_ptr<Design> parse(Parts parts) {
  if (parts[0] == "grid") return std::make_unique<GridDesign>(grid_of(parts.subspan(1)));
  if (parts[0] == "monte-carlo") {
    Draws d = draws_of(parts.subspan(1));
    return std::make_unique<MonteCarloDesign>(std::move(d.distributions), d.runs, d.seed);
  }
  // "per-cell; draws = N; grid; AXES...; monte-carlo; ..."
  if (parts[0] == "per-cell" && parts.size() > 2 && parts[2] == "grid") {
    const std::size_t per_cell = counted(parts[1], "draws");
    std::size_t m = 3;
    while (m < parts.size() && parts[m] != "monte-carlo") ++m;
    if (m == parts.size()) throw std::invalid_argument("a per-cell design ends with its draws (monte-carlo; ...)");
    Draws d = draws_of(parts.subspan(m + 1));
    return std::make_unique<PerCellDesign>(grid_of(parts.subspan(3, m - 3)), std::move(d.distributions), per_cell, d.seed);
  }
  throw std::invalid_argument("not a grid, monte-carlo or per-cell design");
}

}  // namespace

std::unique_ptr<Design> design_from_description(std::string_view description) {
  const std::vector<std::string_view> parts = text::split(description, ';');
  std::unique_ptr<Design> design;
  try {
    design = parse(parts);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("design \"" + std::string(description) + "\": " + e.what());
  }
  // Read back exactly, or not at all: a design that describes itself otherwise is not this one.
  if (design->description() != description) {
    throw std::invalid_argument("design \"" + std::string(description) + "\" reads back as \"" + design->description() + "\"");
  }
  return design;
}

}  // namespace dualcap::sweep
