#include "design_lines.hpp"

#include <stdexcept>
#include <string>

#include "dualcap/master/model/value_text.hpp"
#include "text.hpp"

namespace dualcap::sweep {

std::vector<DesignLine> design_lines(std::string_view content, std::string_view source, std::string_view form) {
  std::vector<DesignLine> result;
  int number = 0;
  for (std::string_view line : text::lines(content)) {
    ++number;
    line = text::trim(line.substr(0, line.find('#')));
    if (line.empty()) continue;
    const auto split = master::model::split_assignment(line);
    if (!split) text::fail_at(source, number, "expected " + std::string(form) + ", got \"" + std::string(line) + "\"");
    DesignLine next{number, nullptr, text::trim(split->value)};
    try {
      next.parameter = &parameter_table().at(split->name);
    } catch (const std::invalid_argument& e) {
      text::fail_at(source, number, e.what());
    }
    for (const DesignLine& earlier : result) {
      if (const auto variable = common_variable(*earlier.parameter, *next.parameter)) {
        text::fail_at(source, number, text::already_set(split->name, *variable, earlier.parameter->name, earlier.number));
      }
    }
    result.push_back(next);
  }
  return result;
}

}  // namespace dualcap::sweep
