// The one declaration of a physics library's parameters: a table beside each parameter struct,
// one row per parameter (its name, unit, kind, rule, description, and how to read and write it
// on the struct). The FMU units declare their variables from these tables, the in-process engine
// sets the structs through them, and the master lists the system's parameters from them; no
// parameter is declared a second time.
//
// `name` is the parameter's one name: the FMU variable ("capture.squeeze_speed"), and in the
// capture system, prefixed by the unit's component ("controller.capture.squeeze_speed").
// `library_field` is how the struct's validate() spells the field in a FieldError, so that a
// rejection is reported under `name`.
#pragma once

#include <functional>
#include <limits>
#include <numbers>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace dualcap {

enum class FieldKind {
  real,
  integer,  // an enumeration or a count, declared as an FMI Integer in [min, max]
  boolean,
};

// The bound an FMU checks when the value is set (the library's validate() checks it again).
enum class FieldRule {
  any,
  positive,
  non_negative,
};

template <class Params>
struct ParameterField {
  std::string name;
  std::string unit;  // of the FMU variable: "deg" where the library keeps radians
  std::string description;
  FieldKind kind = FieldKind::real;
  FieldRule rule = FieldRule::any;
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  std::string library_field;
  std::function<double(const Params&)> get;  // in `unit`
  std::function<void(Params&, double)> set;  // in `unit`; the kind is checked before
};

template <class Params>
using ParameterFields = std::vector<ParameterField<Params>>;

// Builds a table row by row. `member` is a generic lambda giving a reference to the field from a
// const or a mutable Params: [](auto& p) -> auto& { return p.grasp.squeeze_speed; }.
template <class Params>
class FieldTableBuilder {
 public:
  template <class Member>
  ParameterField<Params>& real(std::string name, std::string unit, FieldRule rule, std::string library_field,
                               std::string description, Member member) {
    return add({std::move(name), std::move(unit), std::move(description), FieldKind::real, rule,
                -kInfinity, kInfinity, std::move(library_field),
                [member](const Params& p) { return double{member(p)}; },
                [member](Params& p, double v) { member(p) = v; }});
  }
  // An angle the library keeps in radians, declared in degrees.
  template <class Member>
  ParameterField<Params>& degrees(std::string name, std::string library_field, std::string description,
                                  Member member) {
    return add({std::move(name), "deg", std::move(description), FieldKind::real, FieldRule::any, -kInfinity,
                kInfinity, std::move(library_field),
                [member](const Params& p) { return member(p) / kDegree; },
                [member](Params& p, double v) { member(p) = v * kDegree; }});
  }
  // An enumeration or a whole number in [min, max].
  template <class Member>
  ParameterField<Params>& integer(std::string name, std::string library_field, std::string description,
                                  Member member, double min, double max) {
    return add({std::move(name), "", std::move(description), FieldKind::integer, FieldRule::any, min, max,
                std::move(library_field),
                [member](const Params& p) { return static_cast<double>(member(p)); },
                [member](Params& p, double v) {
                  using Value = std::remove_cv_t<std::remove_reference_t<decltype(member(p))>>;
                  member(p) = static_cast<Value>(static_cast<long>(v));
                }});
  }
  template <class Member>
  ParameterField<Params>& boolean(std::string name, std::string library_field, std::string description,
                                  Member member) {
    return add({std::move(name), "", std::move(description), FieldKind::boolean, FieldRule::any, 0.0, 1.0,
                std::move(library_field),
                [member](const Params& p) { return member(p) ? 1.0 : 0.0; },
                [member](Params& p, double v) { member(p) = v != 0.0; }});
  }
  ParameterFields<Params> take() { return std::move(rows_); }

 private:
  static constexpr double kInfinity = std::numeric_limits<double>::infinity();
  static constexpr double kDegree = std::numbers::pi / 180.0;

  ParameterField<Params>& add(ParameterField<Params> row) { return rows_.emplace_back(std::move(row)); }

  ParameterFields<Params> rows_;
};

}  // namespace dualcap
