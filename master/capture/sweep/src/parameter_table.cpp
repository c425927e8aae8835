#include "dualcap/sweep/parameter_table.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

#include "dualcap/master/model/value_text.hpp"

namespace dualcap::sweep {
namespace {

std::string shown(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

std::string_view trim(std::string_view text) {
  const auto begin = text.find_first_not_of(" \t");
  if (begin == std::string_view::npos) return {};
  const auto end = text.find_last_not_of(" \t");
  return text.substr(begin, end + 1 - begin);
}

// The part of a name after its first '.': "control.tracking_angle" of
// "controller.control.tracking_angle", "stiffness" of "contact.stiffness".
std::string_view after_first_dot(std::string_view name) {
  const auto dot = name.find('.');
  return dot == std::string_view::npos ? std::string_view{} : name.substr(dot + 1);
}

// Levenshtein distance (names are short: a row of the table at a time).
std::size_t edits(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// The row an unknown name most likely means: the one whose name ends in it after the component
// or the group (the release before the system's names dropped them), else the nearest within two
// edits; nothing when that is not one row.
const Parameter* meant(std::span<const Parameter> rows, std::string_view name) {
  const Parameter* found = nullptr;
  int candidates = 0;
  for (const Parameter& p : rows) {
    const std::string_view rest = after_first_dot(p.name);
    if (rest == name || after_first_dot(rest) == name) {
      found = &p;
      ++candidates;
    }
  }
  if (candidates > 0) return candidates == 1 ? found : nullptr;
  std::size_t best = 3;
  for (const Parameter& p : rows) {
    const std::size_t d = edits(p.name, name);
    if (d < best) {
      best = d;
      found = &p;
      candidates = 1;
    } else if (d == best) {
      ++candidates;
    }
  }
  return candidates == 1 ? found : nullptr;
}

}  // namespace

std::optional<std::string> common_variable(const Parameter& a, const Parameter& b) {
  if (&a == &b) return a.name;
  // A run parameter writes no system variable: it is its own.
  const std::vector<std::string> own_a{a.name}, own_b{b.name};
  const auto& left = a.writes.empty() ? own_a : a.writes;
  const auto& right = b.writes.empty() ? own_b : b.writes;
  for (const std::string& x : left) {
    if (std::find(right.begin(), right.end(), x) != right.end()) return x;
  }
  return std::nullopt;
}

ParameterTable::ParameterTable(std::vector<Parameter> parameters) : parameters_(std::move(parameters)) {}

const Parameter* ParameterTable::find(std::string_view name) const noexcept {
  for (const Parameter& p : parameters_) {
    if (p.name == name) return &p;
  }
  for (const Parameter& p : parameters_) {
    if (p.scope != Scope::system) continue;
    for (const std::string& mirror : p.writes) {
      if (mirror == name) return &p;
    }
  }
  return nullptr;
}

const Parameter& ParameterTable::at(std::string_view name) const {
  if (const Parameter* p = find(name)) return *p;
  if (const Parameter* p = meant(parameters_, name)) {
    throw std::invalid_argument("unknown parameter \"" + std::string(name) + "\": did you mean " + p->name +
                                "? (names are the capture system's: dualcap sweep --list-parameters)");
  }
  std::string known;
  for (const Parameter& p : parameters_) known += (known.empty() ? "" : ", ") + p.name;
  throw std::invalid_argument("unknown parameter \"" + std::string(name) + "\" (known: " + known + ")");
}

std::string ParameterTable::listing(const RunSpec& defaults) const {
  std::string text;
  char line[512];
  std::snprintf(line, sizeof line, "%-44s %-10s %-8s %-14s %s\n", "name", "unit", "kind", "value", "description");
  text += line;
  for (const Parameter& p : parameters_) {
    const char* kind = p.kind == ValueKind::real ? "real" : p.kind == ValueKind::integer ? "integer" : "boolean";
    char value[32];
    std::snprintf(value, sizeof value, "%.10g", p.get(defaults));
    std::snprintf(line, sizeof line, "%-44s %-10s %-8s %-14s ", p.name.c_str(), p.unit.empty() ? "1" : p.unit.c_str(),
                  kind, value);
    text.append(line).append(p.description).append("\n");  // a description of any length
    const bool mirrored = p.scope == Scope::system && p.writes.size() > 1;
    if (!mirrored && p.scope != Scope::alias) continue;
    std::string also;
    for (std::size_t i = p.scope == Scope::alias ? 0 : 1; i < p.writes.size(); ++i) also += " " + p.writes[i];
    text += std::string(46, ' ') + (p.scope == Scope::alias ? "alias of:" : "also sets:") + also + "\n";
  }
  return text;
}

void check_kind(const Parameter& parameter, double value) {
  if (!std::isfinite(value)) {
    throw std::invalid_argument(parameter.name + ": " + shown(value) + " is not a finite number");
  }
  if (parameter.kind == ValueKind::integer &&
      (value != std::round(value) || std::abs(value) > static_cast<double>(std::numeric_limits<int>::max()))) {
    throw std::invalid_argument(parameter.name + ": " + shown(value) + " is not a whole number");
  }
  if (parameter.kind == ValueKind::boolean && value != 0.0 && value != 1.0) {
    throw std::invalid_argument(parameter.name + ": " + shown(value) + " is not a boolean (0 or 1)");
  }
}

double parse_value(const Parameter& parameter, std::string_view text) {
  const std::string_view word = trim(text);
  if (parameter.kind == ValueKind::boolean) {
    if (word == "true") return 1.0;
    if (word == "false") return 0.0;
  }
  double value = 0.0;
  const char* end = word.data() + word.size();
  // std::from_chars: locale-independent, and the whole word must be the number.
  const auto [ptr, error] = std::from_chars(word.data(), end, value);
  if (word.empty() || error != std::errc() || ptr != end) {
    throw std::invalid_argument(parameter.name + ": \"" + std::string(text) + "\" is not a number");
  }
  check_kind(parameter, value);
  return value;
}

Assignment parse_assignment(std::string_view text) {
  const auto split = master::model::split_assignment(text);
  if (!split) throw std::invalid_argument("\"" + std::string(text) + "\" is not NAME=VALUE");
  const Parameter& parameter = parameter_table().at(split->name);
  return {&parameter, parse_value(parameter, split->value)};
}

std::vector<Assignment> parse_assignments(std::span<const std::string> texts) {
  std::vector<Assignment> assignments;
  for (std::size_t i = 0; i < texts.size(); ++i) {
    Assignment next = parse_assignment(texts[i]);
    for (std::size_t k = 0; k < assignments.size(); ++k) {
      if (const auto variable = common_variable(*assignments[k].parameter, *next.parameter)) {
        throw std::invalid_argument("\"" + texts[k] + "\" and \"" + texts[i] + "\" both set " + *variable +
                                    ": give each value once");
      }
    }
    assignments.push_back(next);
  }
  return assignments;
}

void apply(RunSpec& spec, std::span<const Assignment> assignments) {
  for (const Assignment& a : assignments) a.parameter->set(spec, a.value);
}

}  // namespace dualcap::sweep
