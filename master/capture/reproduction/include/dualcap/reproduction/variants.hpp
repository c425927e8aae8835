// The sweeps of a reproduction: the paper's grid under the default reading (Tables 1 and 2 as
// printed, capture as a held grasp), the other readings, and the variants that each test one
// plausible cause of a difference from the paper. A variant is a
// set of parameter changes (the names of `dualcap sweep --list-parameters`) applied to every
// run of the paper's grid; nothing about the model is tuned by it, it only asks "what if".
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "dualcap/sweep/monte_carlo.hpp"

namespace dualcap::reproduction {

struct Variant {
  std::string name;                      // directory name and key in the report
  std::string cause;                     // the question it answers, in words
  std::vector<std::string> assignments;  // NAME=VALUE, as for --set
  bool with_cases = false;               // also run Cases 1-3 with figures
  std::string reference;                 // the variant this one changes one choice of ("": none)
};

// The first is the baseline (Table 2 as printed, no assignments).
[[nodiscard]] const std::vector<Variant>& paper_variants();

// The choices of the default reading that the ablation adds to `earlier` (variant only_X) and
// removes from the default (without_X), in the report's order.
[[nodiscard]] const std::vector<std::string>& ablation_choices();

// The variants named in a comma-separated list ("all": every one, "baseline": the first only);
// the baseline is always included, first, and each variant's reference comes before it.
// std::invalid_argument naming an unknown variant.
[[nodiscard]] std::vector<Variant> select_variants(std::string_view names);

// The start's uncertainty of the probability maps: the target's x offset 8-12 mm towards hand 2
// (the default reading's 10 mm, one hand first, its size uncertain), y within +-1 mm and its spin
// within +-5 % of 3 rad/s (as master/capture/sweep/examples/start_uncertainty.dist).
[[nodiscard]] std::vector<sweep::Distribution> start_uncertainty();
// The same in words, for the report ("plant.init.target.dx uniform in [0.008, 0.012], ...").
[[nodiscard]] std::string start_uncertainty_description();

}  // namespace dualcap::reproduction
