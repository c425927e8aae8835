#include "dualcap/scenario/run_summarizer.hpp"

#include <algorithm>
#include <cstdio>

namespace dualcap::scenario {

void fill_plant_signals(const plant::PlantState& state, RunSignals& r) {
  namespace ix = plant::index;
  r.outcome.base = {state.q.segment<2>(ix::base_x), state.q[ix::base_theta], state.qdot.segment<2>(ix::base_x),
                    state.qdot[ix::base_theta]};
  r.outcome.target = state.target();
  for (int k = 0; k < plant::kArms; ++k) r.outcome.elbow_angle[k] = state.q[ix::arm(k) + 1];
  r.target_spin = state.qdot[ix::target_theta];
  r.base_spin = state.qdot[ix::base_theta];
}

bool RunSummarizer::update(const RunSignals& s) {
  if (!started_) {
    summary_.initial_target_spin = s.target_spin;
    started_ = true;
  }
  ++summary_.steps;
  summary_.end_time = s.outcome.time;
  summary_.impacts = s.impacts;
  summary_.final_target_spin = s.target_spin;
  summary_.final_base_spin = s.base_spin;
  summary_.max_normal_force =
      std::max({summary_.max_normal_force, s.normal_force[0], s.normal_force[1]});
  // Copy the verdict (and its reason string) once, when it is decided: no allocation per step.
  const bool was_decided = monitor_.decided();
  if (monitor_.update(s.outcome).outcome != Outcome::undecided && !was_decided) {
    summary_.verdict = monitor_.verdict();
  }
  return monitor_.decided();
}

const RunSummary& RunSummarizer::finish() {
  summary_.verdict = monitor_.finish(summary_.end_time);
  return summary_;
}

std::string json_quoted(std::string_view text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

namespace {
std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}
}  // namespace

std::string to_json(const RunSummary& s) {
  const bool captured = s.verdict.outcome == Outcome::capture;
  std::string j = "{\n";
  j += "  \"outcome\": " + json_quoted(to_string(s.verdict.outcome)) + ",\n";
  j += "  \"reason_kind\": " + json_quoted(to_string(s.verdict.reason_kind)) + ",\n";
  j += "  \"reason\": " + json_quoted(s.verdict.reason) + ",\n";
  j += "  \"decided_time\": " + number(s.verdict.time) + ",\n";
  j += "  \"capture_time\": " + (captured ? number(s.verdict.time) : std::string("null")) + ",\n";
  j += "  \"end_time\": " + number(s.end_time) + ",\n";
  j += "  \"impacts\": [" + std::to_string(s.impacts[0]) + ", " + std::to_string(s.impacts[1]) + "],\n";
  j += "  \"initial_target_angular_velocity\": " + number(s.initial_target_spin) + ",\n";
  j += "  \"final_target_angular_velocity\": " + number(s.final_target_spin) + ",\n";
  j += "  \"final_base_angular_velocity\": " + number(s.final_base_spin) + ",\n";
  j += "  \"max_normal_force\": " + number(s.max_normal_force) + "\n";
  return j + "}\n";
}

}  // namespace dualcap::scenario
