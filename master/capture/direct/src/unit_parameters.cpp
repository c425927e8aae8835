// The capture system's unit parameters from the libraries' tables, and the binding of each onto
// the in-process engine's Setup through the same tables.
#include "dualcap/direct/unit_parameters.hpp"

#include <algorithm>
#include <functional>
#include <map>
#include <stdexcept>

#include "dualcap/contact/parameter_fields.hpp"
#include "dualcap/controller/parameter_fields.hpp"
#include "dualcap/direct/setup.hpp"
#include "dualcap/field_error.hpp"
#include "dualcap/master/model/value_text.hpp"
#include "dualcap/plant/parameter_fields.hpp"

namespace dualcap::direct {
namespace {

// The validate() calls of a Setup, each with the unit parameters it checks.
enum class Part { robot, initial, solver, contact_law, base, control };

// One unit parameter with its place on a Setup.
struct Binding {
  UnitParameter parameter;
  std::string library_field;  // the field its library's validate() names
  Part part = Part::robot;    // which validate() checks it
  std::function<double(const Setup&)> get;
  std::function<void(Setup&, double)> set;
};

class Bindings {
 public:
  Bindings() {
    const Setup defaults = Setup::of_defaults();
    add("plant.", plant::robot_parameter_fields(), Part::robot, [](auto& s) -> auto& { return s.plant; });
    add("plant.", plant::target_inertia_fields(), Part::robot, [](auto& s) -> auto& { return s.plant; });
    add("plant.", plant::initial_condition_fields(), Part::initial, [](auto& s) -> auto& { return s.initial; });
    add("plant.", plant::integrator_fields(), Part::solver, [](auto& s) -> auto& { return s.integrator; });
    add("contact.", contact::contact_parameter_fields(), Part::contact_law, [](auto& s) -> auto& { return s.contact; });
    add("contact.", contact::base_geometry_fields(), Part::base, [](auto& s) -> auto& { return s.base; });
    add("controller.", controller::controller_parameter_fields(), Part::control, [](auto& s) -> auto& { return s.control; });
    add("controller.", plant::robot_parameter_fields(), Part::robot, [](auto& s) -> auto& { return s.plant; });
    for (Binding& b : rows_) b.parameter.start = b.get(defaults);
    parameters_.reserve(rows_.size());
    for (const Binding& b : rows_) parameters_.push_back(b.parameter);
  }

  [[nodiscard]] const std::vector<Binding>& rows() const noexcept { return rows_; }
  [[nodiscard]] const std::vector<UnitParameter>& parameters() const noexcept { return parameters_; }

 private:
  template <class Params, class Access>
  void add(const std::string& component, const ParameterFields<Params>& fields, Part part, Access access) {
    for (const ParameterField<Params>& f : fields) {
      UnitParameter p{component + f.name, f.unit, f.description,
                      f.kind == FieldKind::real      ? ParameterKind::real
                      : f.kind == FieldKind::integer ? ParameterKind::integer
                                                     : ParameterKind::boolean,
                      0.0, f.min, f.max, {}};
      // The first unit to declare a variable name owns the quantity; later ones are its copies.
      const auto [first, fresh] = first_of_.emplace(f.name, p.name);
      if (!fresh) p.copy_of = first->second;
      rows_.push_back({std::move(p), f.library_field, part,
                       [get = f.get, access](const Setup& s) { return get(access(s)); },
                       [set = f.set, access](Setup& s, double v) { set(access(s), v); }});
    }
  }

  std::vector<Binding> rows_;
  std::vector<UnitParameter> parameters_;
  std::map<std::string, std::string, std::less<>> first_of_;  // variable name -> system name
};

const Bindings& bindings() {
  static const Bindings table;
  return table;
}

// A library's rejection renamed to the unit parameter it concerns (its library field in `part`).
[[noreturn]] void rethrow_named(const FieldError& e, Part part) {
  for (const Binding& b : bindings().rows()) {
    if (b.part == part && b.parameter.copy_of.empty() && b.library_field == e.field()) {
      throw FieldError(b.parameter.name, e.rule(), e.value());
    }
  }
  throw e;
}

template <class Check>
void checked(Part part, Check check) {
  try {
    check();
  } catch (const FieldError& e) {
    rethrow_named(e, part);
  }
}

}  // namespace

const std::vector<UnitParameter>& unit_parameters() { return bindings().parameters(); }

std::optional<std::size_t> find_unit_parameter(std::string_view name) noexcept {
  const auto& all = unit_parameters();
  const auto it = std::find_if(all.begin(), all.end(), [&](const UnitParameter& p) { return p.name == name; });
  if (it == all.end()) return std::nullopt;
  return static_cast<std::size_t>(it - all.begin());
}

Settings default_settings() { return settings_of(Setup::of_defaults()); }

Settings settings_of(const Setup& scenario) {
  Settings out;
  for (const Binding& b : bindings().rows()) out.push_back({b.parameter.name, b.get(scenario)});
  return out;
}

Settings paper_settings(double tracking_angle_deg, double speed_ratio, double approach_speed) {
  return settings_of(Setup::paper(tracking_angle_deg, speed_ratio, approach_speed));
}

Setup Setup::of_defaults() {
  Setup s;
  s.initial = plant::default_initial_conditions();
  s.propagate_geometry();
  return s;
}

Setup Setup::of(std::span<const Setting> settings, double communication_step, double contact_step) {
  const auto& rows = bindings().rows();
  Setup s = of_defaults();
  s.communication_step = communication_step;
  s.contact_step = contact_step;
  std::vector<const Setting*> copies;
  for (const Setting& setting : settings) {
    const auto index = find_unit_parameter(setting.name);
    if (!index) throw std::invalid_argument("the capture system has no parameter " + std::string(setting.name));
    const Binding& b = rows[*index];
    if (b.parameter.copy_of.empty()) {
      b.set(s, setting.value);
    } else {
      copies.push_back(&setting);
    }
  }
  s.propagate_geometry();
  // The in-process engine keeps one value of a quantity several units declare.
  for (const Setting* copy : copies) {
    const Binding& b = rows[*find_unit_parameter(copy->name)];
    const double original = rows[*find_unit_parameter(b.parameter.copy_of)].get(s);
    if (copy->value != original) {
      throw std::invalid_argument(std::string(copy->name) + " = " + master::model::to_text(copy->value) + " differs from " +
                                  b.parameter.copy_of + " = " + master::model::to_text(original) +
                                  ": the units share one value of it");
    }
  }
  return s;
}

Setup Setup::validated(std::span<const Setting> settings, double communication_step, double contact_step) {
  Setup s = of(settings, communication_step, contact_step);
  checked(Part::robot, [&] { s.plant.validate(); });
  checked(Part::solver, [&] { s.integrator.validate(); });
  checked(Part::contact_law, [&] { s.contact.validate(); });
  checked(Part::base, [&] { s.base.validate(); });
  checked(Part::control, [&] { s.control.validate(); });
  checked(Part::initial, [&] { s.initial.validate(); });
  s.validate();
  return s;
}

void validate(std::span<const Setting> settings, double communication_step, double contact_step) {
  (void)Setup::validated(settings, communication_step, contact_step);
}

}  // namespace dualcap::direct
