// The rows of the capture system's parameter table, derived: one per unit parameter (the units'
// own declarations, direct::unit_parameters()), its copies in other units as its mirrors; the
// run's own settings; and the aliases.
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "dualcap/master/model/value_text.hpp"
#include "dualcap/sweep/parameter_table.hpp"

namespace dualcap::sweep {
namespace {

// The bound a unit declares, checked when the value is set: "0 .. 2", "> 0".
void check_declared_bounds(const direct::UnitParameter& p, double v) {
  if (p.kind != direct::ParameterKind::real && (v < p.min || v > p.max)) {
    std::string range = master::model::to_text(p.min) + " .. ";
    range += std::isfinite(p.max) ? master::model::to_text(p.max) : std::string("any");
    throw std::invalid_argument(p.name + " must be in " + range + " (got " + master::model::to_text(v) + ")");
  }
}

std::vector<Parameter> unit_rows() {
  const auto& units = direct::unit_parameters();
  std::vector<Parameter> rows;
  for (std::size_t i = 0; i < units.size(); ++i) {
    const direct::UnitParameter& p = units[i];
    if (!p.copy_of.empty()) continue;
    std::vector<std::size_t> targets{i};
    std::vector<std::string> writes{p.name};
    for (std::size_t j = i + 1; j < units.size(); ++j) {
      if (units[j].copy_of == p.name) {
        targets.push_back(j);
        writes.push_back(units[j].name);
      }
    }
    rows.push_back({p.name, p.unit, p.kind, p.description,
                    [i](const RunSpec& s) { return s.settings[i].value; },
                    [targets, &p](RunSpec& s, double v) {
                      check_declared_bounds(p, v);
                      for (const std::size_t t : targets) s.settings[t].value = v;
                    },
                    Scope::system, std::move(writes)});
  }
  return rows;
}

template <class Field>
Parameter run_row(std::string name, std::string unit, std::string description, Field field) {
  return {std::move(name), std::move(unit), ValueKind::real, std::move(description),
          [field](const RunSpec& s) { return double{field(s)}; }, [field](RunSpec& s, double v) { field(s) = v; },
          Scope::run, {}};
}

std::vector<Parameter> run_rows() {
  return {
      run_row("run.step", "s", "communication step", [](auto& s) -> auto& { return s.communication_step; }),
      run_row("run.contact_step", "s", "> 0: sub-steps of at most this length while a hand is in contact (both engines)",
              [](auto& s) -> auto& { return s.contact_step; }),
      run_row("run.end_time", "s", "no capture by then: escape (docs/MODEL.md §5)",
              [](auto& s) -> auto& { return s.options.rules.end_time; }),
      run_row("run.reach_limit", "m", "target centre to base centre beyond this: escape",
              [](auto& s) -> auto& { return s.options.rules.reach_limit; }),
      run_row("run.singular_elbow_sine", "", "|sin phi_2| below this: the arm is singular, escape",
              [](auto& s) -> auto& { return s.options.rules.singular_elbow_sine; }),
  };
}

// An alias setting the rows `expansion` (already in `rows`) to one value; it reads the first.
Parameter alias(const std::vector<Parameter>& rows, std::string name, std::string description,
                std::vector<std::string> expansion) {
  std::vector<const Parameter*> targets;
  for (const std::string& e : expansion) {
    for (const Parameter& row : rows) {
      if (row.name == e) targets.push_back(&row);
    }
  }
  const Parameter& first = *targets.front();
  // The rows' setters are copied: the table's vector may move its rows.
  std::vector<std::function<void(RunSpec&, double)>> setters;
  for (const Parameter* t : targets) setters.push_back(t->set);
  return {std::move(name), first.unit, first.kind, std::move(description), first.get,
          [setters](RunSpec& s, double v) {
            for (const auto& set : setters) set(s, v);
          },
          Scope::alias, std::move(expansion)};
}

// The paper's V_h, and both arms' link parameters at once (the arms are mirror images,
// docs/MODEL.md §1.4): a grid axis moves both.
std::vector<Parameter> aliases(const std::vector<Parameter>& rows) {
  std::vector<Parameter> out;
  out.push_back(alias(rows, "V_h", "the paper's V_h: the plant's initial hand speed and the approach command (Table 2)",
                      {"plant.init.approach_speed", "controller.control.approach_speed"}));
  const std::string left = "plant.arm1.", right = "plant.arm2.";
  for (const Parameter& row : rows) {
    if (row.name.rfind(left + "link", 0) != 0) continue;
    const std::string link_field = row.name.substr(left.size());  // "link2.mass"
    out.push_back(alias(rows, "both_arms." + link_field, "both arms' " + link_field + " (reads arm 1)",
                        {row.name, right + link_field}));
  }
  return out;
}

std::vector<Parameter> capture_parameters() {
  std::vector<Parameter> rows = unit_rows();
  for (Parameter& r : run_rows()) rows.push_back(std::move(r));
  std::vector<Parameter> more = aliases(rows);
  for (Parameter& a : more) rows.push_back(std::move(a));
  return rows;
}

}  // namespace

const ParameterTable& parameter_table() {
  static const ParameterTable table(capture_parameters());
  return table;
}

}  // namespace dualcap::sweep
