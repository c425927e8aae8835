#include "dualcap/sweep/design.hpp"

#include <stdexcept>

#include "text.hpp"

namespace dualcap::sweep {

GridDesign::GridDesign(Grid grid) : grid_(std::move(grid)), size_(grid_.size()) {
  for (const GridAxis& axis : grid_.axes) parameters_.push_back(axis.parameter);
}

void GridDesign::values(std::size_t id, std::span<double> out) const {
  if (id >= size_) throw std::out_of_range("run id " + std::to_string(id) + " of a grid of " + std::to_string(size_));
  // Mixed radix, last axis fastest.
  for (std::size_t a = grid_.axes.size(); a-- > 0;) {
    const auto& values = grid_.axes[a].values;
    out[a] = values[id % values.size()];
    id /= values.size();
  }
}

std::string GridDesign::description() const {
  std::string text = "grid";
  for (const GridAxis& axis : grid_.axes) {
    text += "; " + axis.parameter->name + " =";
    for (std::size_t i = 0; i < axis.values.size(); ++i) text += (i == 0 ? " " : ", ") + text::number(axis.values[i]);
  }
  return text;
}

RunSpec run_spec(const RunSpec& base, const Design& design, std::size_t id) {
  const auto parameters = design.parameters();
  std::vector<double> values(parameters.size());
  design.values(id, values);
  RunSpec spec = base;
  for (std::size_t i = 0; i < parameters.size(); ++i) parameters[i]->set(spec, values[i]);
  return spec;
}

}  // namespace dualcap::sweep
