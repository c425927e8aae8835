#include "dualcap/reproduction/statements.hpp"

#include <algorithm>
#include <iterator>

#include "dualcap/scenario/paper_cases.hpp"

#include "format.hpp"

namespace dualcap::reproduction {
namespace {

using scenario::Outcome;

std::string describe(const RunResult& r) {
  if (r.failed) return "the run failed";
  return std::string(scenario::to_string(r.outcome)) + ": " + r.reason;
}

// Cases (Sec. 6.1), read at their grid point.
Finding case_finding(const SweepResults& results, int number) {
  const scenario::PaperCase c = *scenario::paper_case(number);
  Finding f{format("Case %d", number),
            format("Case %d (theta_h %g, K_h %g, V_h %g): %s, %s", number, c.tracking_angle_deg, c.speed_ratio,
                   c.approach_speed, scenario::to_string(c.paper_outcome), c.paper_statement),
            "", Verdict::not_evaluated};
  const auto run = results.at(c.tracking_angle_deg, c.speed_ratio, c.approach_speed);
  if (!run) {
    f.ours = "not in this sweep's grid";
    return f;
  }
  f.ours = describe(*run) + format(" (impacts %d + %d)", run->impacts[0], run->impacts[1]);
  if (run->failed || run->outcome != c.paper_outcome) {
    f.verdict = Verdict::not_reproduced;
    return f;
  }
  // The paper gives a time for Cases 1 (about 14 s) and 3 (about 4 s): within a factor of 1.5
  // and, for the escape, by an arm losing the target rather than by the end time: reproduced;
  // the right outcome otherwise: partly.
  const auto about = [&](double paper_time) {
    return run->decided_time >= paper_time / 1.5 && run->decided_time <= paper_time * 1.5;
  };
  if (number == 1) {
    const bool by_arm = run->reason_kind != scenario::Reason::end_time;
    f.verdict = by_arm && about(14.0) ? Verdict::reproduced : Verdict::partly;
  } else if (number == 3) {
    f.verdict = about(4.0) ? Verdict::reproduced : Verdict::partly;
  } else {
    f.verdict = Verdict::reproduced;
  }
  return f;
}

// Counts of one outcome along one axis, in the axis' order.
std::vector<int> series(const std::map<double, Tally>& axis, Outcome outcome) {
  std::vector<int> counts;
  for (const auto& [value, t] : axis) counts.push_back(t.count(outcome));
  return counts;
}

std::string listing(const std::map<double, Tally>& axis, Outcome outcome, const char* unit_format) {
  std::string text;
  for (const auto& [value, t] : axis) {
    if (!text.empty()) text += ", ";
    text += format(unit_format, value) + format(": %d", t.count(outcome));
  }
  return text;
}

// "Increases with": non-decreasing with the last above the first: reproduced; the last above
// the first only: partly; otherwise (or no such outcome at all): not reproduced.
Verdict increasing(const std::vector<int>& counts) {
  if (counts.size() < 2 || counts.back() <= counts.front()) return Verdict::not_reproduced;
  return std::is_sorted(counts.begin(), counts.end()) ? Verdict::reproduced : Verdict::partly;
}

Finding increases_with_speed(const Tallies& t, Outcome outcome, std::string key, std::string paper) {
  Finding f{std::move(key), std::move(paper), "", Verdict::not_evaluated};
  if (t.by_approach_speed.size() < 2) {
    f.ours = "the sweep has fewer than two V_h";
    return f;
  }
  f.ours = std::string(scenario::to_string(outcome)) + " per V_h: " + listing(t.by_approach_speed, outcome, "%g m/s");
  f.verdict = t.total.count(outcome) == 0 ? Verdict::not_reproduced : increasing(series(t.by_approach_speed, outcome));
  return f;
}

Finding repeated_impacts(const Tallies& t) {
  Finding f{"repeated impacts", "capture follows repeated, alternating impacts of the two hands (Cases 1-3, Sec. 4.2)",
            "", Verdict::not_evaluated};
  const int captures = t.total.capture;
  if (captures == 0) {
    f.ours = "no capture in this sweep";
    f.verdict = Verdict::not_reproduced;
    return f;
  }
  const int repeated = captures - t.total.first_contact_captures;
  f.ours = format("%d of %d captures after more than one impact of a hand; %d at the first contact", repeated, captures,
                  t.total.first_contact_captures);
  // Most captures after repeated impacts: reproduced; some: partly; none: not reproduced.
  f.verdict = 2 * repeated > captures ? Verdict::reproduced : repeated > 0 ? Verdict::partly : Verdict::not_reproduced;
  return f;
}

Finding base_collisions_at_small_speed_ratio(const Tallies& t) {
  Finding f{"red at small K_h", "base collisions are frequent when K_h is small", "", Verdict::not_evaluated};
  const int collisions = t.total.base_collision;
  if (t.by_speed_ratio.size() < 2) {
    f.ours = "the sweep has fewer than two K_h";
    return f;
  }
  f.ours = "base_collision per K_h: " + listing(t.by_speed_ratio, Outcome::base_collision, "%g");
  if (collisions == 0) {
    f.verdict = Verdict::not_reproduced;
    return f;
  }
  // The smallest third of the K_h values holds at least half of the collisions and the K_h with
  // the most collisions is among them: reproduced; that third holds more than its share of the
  // values: partly.
  const std::size_t small = std::max<std::size_t>(1, t.by_speed_ratio.size() / 3);
  const std::vector<int> counts = series(t.by_speed_ratio, Outcome::base_collision);
  int in_small = 0;
  for (std::size_t i = 0; i < small; ++i) in_small += counts[i];
  const auto most = static_cast<std::size_t>(std::distance(counts.begin(), std::max_element(counts.begin(), counts.end())));
  const double share = static_cast<double>(in_small) / collisions;
  const double fair_share = static_cast<double>(small) / static_cast<double>(counts.size());
  f.verdict = share >= 0.5 && most < small ? Verdict::reproduced : share > fair_share ? Verdict::partly : Verdict::not_reproduced;
  return f;
}

Finding most_captures_at_65(const Tallies& t) {
  Finding f{"most green at 65°", "theta_h = 65° gives the most captures", "", Verdict::not_evaluated};
  const auto at65 = t.by_tracking_angle.find(65.0);
  if (at65 == t.by_tracking_angle.end() || t.by_tracking_angle.size() < 2) {
    f.ours = "the sweep does not vary theta_h through 65°";
    return f;
  }
  f.ours = "capture per theta_h: " + listing(t.by_tracking_angle, Outcome::capture, "%g°");
  int best = 0, at_best = 0;
  for (const auto& [angle, tally] : t.by_tracking_angle) best = std::max(best, tally.capture);
  for (const auto& [angle, tally] : t.by_tracking_angle) at_best += tally.capture == best ? 1 : 0;
  // 65° alone at the maximum: reproduced; tied at the maximum: partly.
  f.verdict = at65->second.capture < best ? Verdict::not_reproduced
              : at_best == 1              ? Verdict::reproduced
                                          : Verdict::partly;
  return f;
}

Finding tracking_angle_below_90_helps(const Tallies& t) {
  Finding f{"θ_h < 90° helps", "with theta_h below 90° the hands close in and capture is easier", "",
            Verdict::not_evaluated};
  const auto at90 = t.by_tracking_angle.find(90.0);
  if (at90 == t.by_tracking_angle.end() || t.by_tracking_angle.size() < 2) {
    f.ours = "the sweep does not vary theta_h from 90°";
    return f;
  }
  double sum = 0.0;
  int angles = 0;
  for (const auto& [angle, tally] : t.by_tracking_angle) {
    if (angle < 90.0) {
      sum += tally.capture;
      ++angles;
    }
  }
  const double mean_below = angles > 0 ? sum / angles : 0.0;
  f.ours = format("captures at 90°: %d; mean over theta_h < 90°: %.1f", at90->second.capture, mean_below);
  // More captures on average below 90° than at 90°: reproduced.
  f.verdict = mean_below > at90->second.capture ? Verdict::reproduced : Verdict::not_reproduced;
  return f;
}

}  // namespace

const char* to_string(Verdict verdict) {
  switch (verdict) {
    case Verdict::reproduced: return "reproduced";
    case Verdict::partly: return "partly";
    case Verdict::not_reproduced: return "not reproduced";
    case Verdict::not_evaluated: return "not evaluated";
  }
  return "unknown";
}

const char* symbol(Verdict verdict) {
  switch (verdict) {
    case Verdict::reproduced: return "✓";
    case Verdict::partly: return "~";
    case Verdict::not_reproduced: return "✗";
    case Verdict::not_evaluated: return "–";
  }
  return "?";
}

int Tally::count(Outcome outcome) const {
  switch (outcome) {
    case Outcome::capture: return capture;
    case Outcome::base_collision: return base_collision;
    case Outcome::escape: return escape;
    case Outcome::undecided: return failed;
  }
  return 0;
}

Tallies tally(const SweepResults& results) {
  Tallies t;
  for (const RunResult& r : results.runs) {
    for (Tally* each : {&t.total, &t.by_approach_speed[r.approach_speed], &t.by_tracking_angle[r.tracking_angle_deg],
                        &t.by_speed_ratio[r.speed_ratio]}) {
      if (r.failed) {
        ++each->failed;
        continue;
      }
      switch (r.outcome) {
        case Outcome::capture:
          ++each->capture;
          if (r.impacts[0] <= 1 && r.impacts[1] <= 1) ++each->first_contact_captures;
          break;
        case Outcome::base_collision: ++each->base_collision; break;
        case Outcome::escape:
          ++each->escape;
          switch (r.reason_kind) {
            case scenario::Reason::end_time: ++each->escapes_by_end_time; break;
            case scenario::Reason::target_out_of_reach: ++each->escapes_out_of_reach; break;
            case scenario::Reason::arm_singular: ++each->escapes_singular; break;
            case scenario::Reason::arm_cannot_reach: ++each->escapes_cannot_reach; break;
            default: break;
          }
          break;
        case Outcome::undecided: ++each->failed; break;
      }
    }
  }
  return t;
}

std::vector<Finding> evaluate_statements(const SweepResults& results) {
  const Tallies t = tally(results);
  return {
      case_finding(results, 1),
      case_finding(results, 2),
      case_finding(results, 3),
      repeated_impacts(t),
      increases_with_speed(t, Outcome::capture, "green ↑ with V_h", "captures increase with V_h"),
      base_collisions_at_small_speed_ratio(t),
      increases_with_speed(t, Outcome::base_collision, "red ↑ with V_h", "base collisions increase with V_h"),
      most_captures_at_65(t),
      tracking_angle_below_90_helps(t),
  };
}

}  // namespace dualcap::reproduction
