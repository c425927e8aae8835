// Crafted sweep results for the tests of the statements and the report.
#pragma once

#include <array>

#include "dualcap/reproduction/sweep_results.hpp"

namespace dualcap::reproduction::crafted {

inline RunResult run(double theta, double k, double v, scenario::Outcome outcome, double time = 1.0,
                     std::array<int, 2> impacts = {2, 2}, scenario::Reason reason = scenario::Reason::none) {
  RunResult r;
  r.tracking_angle_deg = theta;
  r.speed_ratio = k;
  r.approach_speed = v;
  r.outcome = outcome;
  r.decided_time = time;
  r.impacts = impacts;
  r.reason_kind = reason;
  r.reason = "(words for people: no code reads them)";
  return r;
}

}  // namespace dualcap::reproduction::crafted
