// The parameters of the capture system's three units under their system names
// (component.variable, as `dualcap info build/capture.ssp` shows them), taken from the physics
// libraries' parameter tables, the same tables the FMUs declare their variables from. A point of
// a case or a sweep is a value for each of them (Settings). This header names no physics type:
// sweeps and the reproduction work with names and values; the engines turn them into runs.
#pragma once

#include <cstddef>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace dualcap::direct {

enum class ParameterKind {
  real,
  integer,  // an enumeration or a count in [min, max]
  boolean,
};

struct UnitParameter {
  std::string name;  // "controller.capture.squeeze_speed"
  std::string unit;  // the FMU variable's ("deg" where the library keeps radians)
  std::string description;
  ParameterKind kind = ParameterKind::real;
  double start = 0.0;  // the unit's default, its FMU start value
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  // A unit that declares a variable an earlier unit (plant, contact, controller in that order)
  // declares too, under the same name, declares the same quantity: the robot's mass properties and
  // geometry in plant and controller, the radii and the base size in contact. Such a copy names
  // the first declaration here; it always takes the same value. Empty: not a copy.
  std::string copy_of;
};

// Plant, contact, controller; each unit's parameters in its declaration order.
[[nodiscard]] const std::vector<UnitParameter>& unit_parameters();
[[nodiscard]] std::optional<std::size_t> find_unit_parameter(std::string_view name) noexcept;

// One value for one unit parameter; `name` is the parameter's own (it lives as long as the table).
struct Setting {
  std::string_view name;
  double value = 0.0;
  bool operator==(const Setting&) const = default;
};
// A value for every unit parameter, in unit_parameters() order.
using Settings = std::vector<Setting>;

// The units' defaults (their FMU start values).
[[nodiscard]] Settings default_settings();
// The defaults with the paper's parameter triple (Sec. 6): theta_h in degrees, K_h, and V_h in m/s
// as the hands' initial speed and the approach command.
[[nodiscard]] Settings paper_settings(double tracking_angle_deg, double speed_ratio, double approach_speed);

// The settings checked as the units check them at initialization, with a rejection named by the
// parameter ("controller.capture.squeeze_speed must be finite and >= 0 (got -1)", a
// dualcap::FieldError): every library's validate(), the copies equal to what they copy, the
// communication step and the contact step. Throws std::invalid_argument.
void validate(std::span<const Setting> settings, double communication_step, double contact_step);

}  // namespace dualcap::direct
