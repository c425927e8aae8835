#include "dualcap/fmu/units.hpp"

#include <array>
#include <numbers>

namespace dualcap::fmu {
namespace {

constexpr std::array<UnitDefinition, 21> kUnits{{
    {.name = "m", .m = 1},
    {.name = "m2", .m = 2},
    {.name = "s", .s = 1},
    {.name = "kg", .kg = 1},
    {.name = "rad", .rad = 1},
    {.name = "deg", .rad = 1, .factor = std::numbers::pi / 180.0},
    {.name = "m/s", .m = 1, .s = -1},
    {.name = "rad/s", .s = -1, .rad = 1},
    {.name = "1/s", .s = -1},
    {.name = "N", .kg = 1, .m = 1, .s = -2},
    {.name = "N.m", .kg = 1, .m = 2, .s = -2},
    {.name = "N/m", .kg = 1, .s = -2},
    {.name = "N.s/m", .kg = 1, .s = -1},
    {.name = "N.m.s/rad", .kg = 1, .m = 2, .s = -1, .rad = -1},
    {.name = "N.m/rad", .kg = 1, .m = 2, .s = -2, .rad = -1},
    {.name = "kg.m2", .kg = 1, .m = 2},
    {.name = "kg.m/s", .kg = 1, .m = 1, .s = -1},
    {.name = "kg.m2/s", .kg = 1, .m = 2, .s = -1},
    {.name = "J", .kg = 1, .m = 2, .s = -2},
    {.name = "N/s", .kg = 1, .m = 1, .s = -3},
    {.name = "kg/s", .kg = 1, .s = -1},
}};

}  // namespace

std::span<const UnitDefinition> unit_catalogue() { return kUnits; }

const UnitDefinition* find_unit(std::string_view name) {
  for (const auto& u : kUnits) {
    if (u.name == name) return &u;
  }
  return nullptr;
}

}  // namespace dualcap::fmu
