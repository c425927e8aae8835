#include "dualcap/scenario/outcome.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>

namespace dualcap::scenario {

const char* to_string(Outcome outcome) {
  switch (outcome) {
    case Outcome::undecided: return "undecided";
    case Outcome::capture: return "capture";
    case Outcome::base_collision: return "base_collision";
    case Outcome::escape: return "escape";
  }
  return "unknown";
}

void OutcomeRules::validate() const {
  auto positive = [](double v, const char* name) {
    if (!(std::isfinite(v) && v > 0.0)) {
      throw std::invalid_argument(std::string(name) + " must be finite and > 0 (got " +
                                  std::to_string(v) + ")");
    }
  };
  positive(end_time, "end_time");
  positive(reach_limit, "reach_limit");
  positive(singular_elbow_sine, "singular_elbow_sine");
  if (singular_elbow_sine >= 1.0) {
    throw std::invalid_argument("singular_elbow_sine must be < 1 (got " +
                                std::to_string(singular_elbow_sine) + ")");
  }
}

OutcomeMonitor::OutcomeMonitor(const OutcomeRules& rules) : rules_(rules) { rules_.validate(); }

namespace {
// The verdict's reason is formatted once per run, never per step.
template <class... Args>
std::string format(const char* fmt, Args... args) {
  char buf[256];
  std::snprintf(buf, sizeof buf, fmt, args...);
  return buf;
}
}  // namespace

void OutcomeMonitor::decide(Outcome outcome, double time, std::string reason) {
  verdict_ = {outcome, time, std::move(reason)};
}

const OutcomeVerdict& OutcomeMonitor::update(const OutcomeSignals& s) {
  if (decided()) return verdict_;
  if (s.in_contact[0] && s.in_contact[1]) {
    decide(Outcome::capture, s.time, format("both hands in contact at t = %.3f s", s.time));
  } else if (s.base_distance <= 0.0) {
    decide(Outcome::base_collision, s.time,
           format("target touches the base at t = %.3f s (distance %.4f m)", s.time,
                  s.base_distance));
  } else if (const double d = (s.target_position - s.base_position).norm(); d > rules_.reach_limit) {
    decide(Outcome::escape, s.time,
           format("target out of reach at t = %.3f s (%.3f m from the base > %.3f m)", s.time, d,
                  rules_.reach_limit));
  } else {
    for (int k = 0; k < 2; ++k) {
      const double sine = std::abs(std::sin(s.elbow_angle[k]));
      if (sine < rules_.singular_elbow_sine) {
        decide(Outcome::escape, s.time,
               format("arm %d singular at t = %.3f s (|sin phi_2| = %.4f)", k + 1, s.time,
                      sine));
        break;
      }
    }
  }
  if (!decided() && s.time >= rules_.end_time) finish(s.time);
  return verdict_;
}

const OutcomeVerdict& OutcomeMonitor::finish(double time) {
  if (!decided()) {
    decide(Outcome::escape, time, format("no capture by the end time t = %.3f s", time));
  }
  return verdict_;
}

}  // namespace dualcap::scenario
