// A unit whose parameters are the physics libraries' parameter tables (dualcap/parameter_field.hpp):
// one FMI parameter per row, declared from the row (name, unit, kind, bound, description, the
// library field a rejection names) with its start from the library's defaults. The values live in
// the unit's variables; read() writes them into the library's struct when the unit builds its
// physics.
#pragma once

#include <cmath>
#include <cstddef>
#include <deque>

#include "dualcap/fmu/model.hpp"
#include "dualcap/parameter_field.hpp"

namespace dualcap::fmus {

// The variables one table was declared as.
template <class Params>
struct DeclaredFields {
  const ParameterFields<Params>* fields = nullptr;
  std::size_t first = 0;  // the first slot
};

class FieldUnit : public fmu::Model {
 protected:
  using fmu::Model::Model;

  template <class Params>
  DeclaredFields<Params> declare(const ParameterFields<Params>& fields, const Params& defaults) {
    const DeclaredFields<Params> declared{&fields, slots_.size()};
    for (const ParameterField<Params>& f : fields) {
      Slot& slot = slots_.emplace_back();
      const double start = f.get(defaults);
      if (f.kind == FieldKind::boolean) {
        parameter(f.name, slot.boolean, start != 0.0, f.description).library_field(f.library_field);
        continue;
      }
      fmu::VariableBuilder v = f.kind == FieldKind::real
                                   ? parameter(f.name, slot.real, start, f.unit, f.description)
                                   : parameter(f.name, slot.integer, static_cast<int>(start), f.description);
      v.library_field(f.library_field);
      if (f.rule == FieldRule::positive) v.check(fmu::Check::positive);
      if (f.rule == FieldRule::non_negative) v.check(fmu::Check::non_negative);
      if (std::isfinite(f.min)) v.min(f.min);
      if (std::isfinite(f.max)) v.max(f.max);
    }
    return declared;
  }

  // The variables' values written into `out` (what the table does not name is left as it is).
  template <class Params>
  void read(const DeclaredFields<Params>& declared, Params& out) const {
    std::size_t i = declared.first;
    for (const ParameterField<Params>& f : *declared.fields) {
      const Slot& slot = slots_[i++];
      f.set(out, f.kind == FieldKind::real      ? slot.real
                 : f.kind == FieldKind::integer ? static_cast<double>(slot.integer)
                                                : (slot.boolean ? 1.0 : 0.0));
    }
  }

 private:
  struct Slot {
    double real = 0.0;
    int integer = 0;
    bool boolean = false;
  };
  std::deque<Slot> slots_;  // a deque: the variables keep pointing at their slots as it grows
};

}  // namespace dualcap::fmus
