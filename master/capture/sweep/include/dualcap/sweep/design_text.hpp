// A design read back from its one-line description (Design::description(), sweep.json's
// "design"): what merge checks the shards' parameter columns against, knowing only sweep.json.
#pragma once

#include <memory>
#include <string_view>

#include "dualcap/sweep/design.hpp"

namespace dualcap::sweep {

// The grid, Monte Carlo or per-cell design whose description() is `description`.
// std::invalid_argument for a text that is not one (or does not describe itself back exactly).
[[nodiscard]] std::unique_ptr<Design> design_from_description(std::string_view description);

}  // namespace dualcap::sweep
