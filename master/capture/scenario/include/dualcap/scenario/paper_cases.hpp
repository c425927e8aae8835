// The three representative cases of Sec. 6.1 and what the paper reports for each.
#pragma once

#include <array>
#include <optional>

#include "dualcap/scenario/outcome.hpp"

namespace dualcap::scenario {

struct PaperCase {
  int number = 0;
  double tracking_angle_deg = 0.0;  // theta_h
  double speed_ratio = 0.0;         // K_h
  double approach_speed = 0.0;      // V_h, m/s
  Outcome paper_outcome = Outcome::undecided;
  const char* paper_statement = "";
};

inline constexpr std::array<PaperCase, 3> kPaperCases{{
    {1, 80.0, 13.0, 0.10, Outcome::escape,
     "gets away: the left hand no longer reaches the target at about 14 s"},
    {2, 75.0, 1.0, 0.05, Outcome::base_collision, "the target is pushed into the base"},
    {3, 65.0, 7.0, 0.25, Outcome::capture,
     "captured at about 4 s; base and target then rotate together"},
}};

// nullopt for a number that is not 1, 2 or 3.
std::optional<PaperCase> paper_case(int number);

}  // namespace dualcap::scenario
