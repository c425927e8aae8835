// The units our variables may name, with their SI base-unit exponents (fmi2Unit/BaseUnit).
// modelDescription.xml declares, in UnitDefinitions, exactly the units its variables use.
#pragma once

#include <span>
#include <string_view>

namespace dualcap::fmu {

struct UnitDefinition {
  std::string_view name;
  int kg = 0, m = 0, s = 0, rad = 0;  // the base units our physics needs (A, K, mol, cd: 0)
  double factor = 1.0;                // value in base units = factor * value
};

std::span<const UnitDefinition> unit_catalogue();
const UnitDefinition* find_unit(std::string_view name);  // nullptr if not in the catalogue

}  // namespace dualcap::fmu
