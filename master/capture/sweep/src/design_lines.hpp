// The lines of a design file (a grid or a distribution file), private to the sweep library.
#pragma once

#include <string_view>
#include <vector>

#include "dualcap/sweep/parameter_table.hpp"

namespace dualcap::sweep {

struct DesignLine {
  int number = 0;                     // 1-based, for messages
  const Parameter* parameter = nullptr;
  std::string_view value;             // the text after '=', trimmed
};

// The NAME = ... lines of `content` (what follows '#' and blank lines skipped), each with its
// parameter from the table. A line that is not NAME = ... (`form` says what it should be:
// "NAME = VALUES"), names no parameter, or sets a variable an earlier line sets is refused as
// std::invalid_argument "source:line: reason".
[[nodiscard]] std::vector<DesignLine> design_lines(std::string_view content, std::string_view source,
                                                   std::string_view form);

}  // namespace dualcap::sweep
