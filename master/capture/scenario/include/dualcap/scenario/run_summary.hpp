// What a run is reported as (summary.json, one row of sweep.csv), computed from per-step signals
// by the same code whichever path (FMUs through the master, or the in-process libraries) ran it.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include "dualcap/scenario/outcome.hpp"

namespace dualcap::scenario {

struct RunSummary {
  OutcomeVerdict verdict;
  double end_time = 0.0;  // last communication point simulated
  std::int64_t steps = 0;
  std::array<int, 2> impacts{0, 0};
  double initial_target_spin = 0.0;
  double final_target_spin = 0.0;
  double final_base_spin = 0.0;
  double max_normal_force = 0.0;
};

// A JSON string literal of `text`: quotes, backslashes and control characters escaped.
std::string json_quoted(std::string_view text);

// summary.json's content (one object, keys in a fixed order).
std::string to_json(const RunSummary& summary);

}  // namespace dualcap::scenario
