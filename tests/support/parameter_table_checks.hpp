// Checks every physics library's parameter table passes (dualcap/parameter_field.hpp): unique
// names, each row reads and writes the field it names, and the library's validate() refuses a
// value breaking the row's rule under the row's library_field (which is how a refusal gets the
// parameter's own name in the FMUs and the sweeps).
#pragma once

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "dualcap/field_error.hpp"
#include "dualcap/parameter_field.hpp"

namespace dualcap::testing {

template <class Params>
void expect_table_consistent(const ParameterFields<Params>& fields, const Params& defaults) {
  std::set<std::string> names;
  for (const ParameterField<Params>& f : fields) {
    EXPECT_TRUE(names.insert(f.name).second) << f.name << " twice";
    Params p = defaults;
    const double start = f.get(p);
    const double other = f.kind == FieldKind::real ? start + 0.5 : (start == f.max ? f.min : start + 1.0);
    f.set(p, other);
    EXPECT_EQ(f.get(p), other) << f.name << " does not read what it writes";
    f.set(p, start);
    EXPECT_EQ(f.get(p), start) << f.name;
    if (f.rule == FieldRule::any) continue;
    Params bad = defaults;
    f.set(bad, f.rule == FieldRule::positive ? 0.0 : -1.0);
    try {
      bad.validate();
      ADD_FAILURE() << f.name << ": validate() accepts a value its rule refuses";
    } catch (const FieldError& e) {
      EXPECT_EQ(e.field(), f.library_field) << f.name;
    }
  }
}

}  // namespace dualcap::testing
