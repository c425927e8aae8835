// The paper's statements (Sec. 6.1-6.2, docs/MODEL.md §5) evaluated on one sweep over the paper's
// grid: the three cases (read at their grid points) and the trends over V_h, K_h and theta_h.
// Each verdict follows a rule written next to the statement in statements.cpp, so the same
// numbers always give the same verdict.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "dualcap/reproduction/sweep_results.hpp"

namespace dualcap::reproduction {

enum class Verdict { reproduced, partly, not_reproduced, not_evaluated };
[[nodiscard]] const char* to_string(Verdict verdict);
[[nodiscard]] const char* symbol(Verdict verdict);  // for tables: ✓ ~ ✗ –

struct Tally {
  int capture = 0, base_collision = 0, escape = 0, failed = 0;
  int first_contact_captures = 0;  // captured with one impact per hand: at the first (bilateral) contact
  int escapes_by_end_time = 0;     // escapes because nothing was decided by the end time
  int escapes_out_of_reach = 0;    // escapes because the target left the arms' reach
  int escapes_singular = 0;        // escapes because an arm became singular
  int escapes_cannot_reach = 0;    // escapes because the tracking arm could not reach its point
  [[nodiscard]] int runs() const { return capture + base_collision + escape + failed; }
  [[nodiscard]] int count(scenario::Outcome outcome) const;
};

struct Tallies {
  Tally total;
  std::map<double, Tally> by_approach_speed, by_tracking_angle, by_speed_ratio;
};

[[nodiscard]] Tallies tally(const SweepResults& results);

struct Finding {
  std::string key;    // short name for the summary table's column
  std::string paper;  // what the paper says
  std::string ours;   // what this sweep gives, with the numbers
  Verdict verdict = Verdict::not_evaluated;
};

// In a fixed order: Case 1, Case 2, Case 3, repeated impacts, then the trends.
[[nodiscard]] std::vector<Finding> evaluate_statements(const SweepResults& results);

}  // namespace dualcap::reproduction
