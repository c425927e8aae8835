// A system checked against its FMUs: every component loaded (Fmu::load), every connector and
// connection checked for existence, causality, type and unit, every parameter binding resolved
// to a start value, the stepping order derived. Instances are made later, by SystemSimulation,
// so one System can be run many times (sweeps).
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "dualcap/master/fmi/fmu.hpp"
#include "dualcap/master/ssp/system_structure.hpp"
#include "dualcap/master/system/coupling.hpp"
#include "dualcap/master/system/stepping_order.hpp"

namespace dualcap::master {

// --set component.variable=VALUE (or a system connector) on a system.
struct SystemStartValue {
  Port port;
  model::Value value;
};

class System {
 public:
  // Loads every component's FMU (one Fmu per distinct file, shared by its instances) and checks
  // the description against them. Throws LoadError "<ssd or ssv>:<line>: <reason>" for a
  // connector that is not a variable of the FMU or whose kind, type or unit differs from it,
  // a connection to an unknown component or connector, between two outputs or two inputs, to
  // a parameter, of different types or units, an input driven twice, a parameter that names
  // no variable, cannot be set, has the wrong type or unit or an invalid value, and an
  // algebraic loop; and the FMUs' own LoadError, prefixed with the component.
  [[nodiscard]] static System load(const ssp::SystemStructure& structure, const LoadOptions& options = {});

  [[nodiscard]] const std::string& source() const noexcept { return source_; }
  [[nodiscard]] const std::string& name() const noexcept { return name_; }
  [[nodiscard]] std::span<const SystemComponent> components() const noexcept { return components_; }
  [[nodiscard]] std::span<const SystemConnector> connectors() const noexcept { return connectors_; }
  [[nodiscard]] std::span<const Coupling> couplings() const noexcept { return couplings_; }
  [[nodiscard]] const SteppingOrder& order() const noexcept { return order_; }
  [[nodiscard]] std::optional<double> start_time() const noexcept { return start_time_; }
  [[nodiscard]] std::optional<double> stop_time() const noexcept { return stop_time_; }
  [[nodiscard]] const ssp::CoSimulationHints& hints() const noexcept { return hints_; }

  // "component.variable" (split at the first '.'), or the name of a system connector.
  [[nodiscard]] std::optional<Port> find(std::string_view name) const;
  [[nodiscard]] std::string name_of(const Port& port) const;
  [[nodiscard]] model::VariableType type_of(const Port& port) const;
  [[nodiscard]] std::string unit_of(const Port& port) const;
  // The coupling that drives `port` (an input), if any.
  [[nodiscard]] std::optional<std::size_t> driver_of(const Port& port) const;
  // The inputs of components that no connection drives, in component and variable order: they
  // keep their start value for the whole run (a deleted connection looks just like this).
  [[nodiscard]] std::vector<Port> undriven_inputs() const;

 private:
  System() = default;

  std::string source_;
  std::string name_;
  std::vector<SystemComponent> components_;
  std::vector<SystemConnector> connectors_;
  std::vector<Coupling> couplings_;
  SteppingOrder order_;
  std::optional<double> start_time_, stop_time_;
  ssp::CoSimulationHints hints_;

  friend class SystemLoader;
};

// "NAME=VALUE" for a system: NAME is component.variable (a parameter, an unconnected input or a
// variable with initial exact/approx, as for one FMU) or a system input/parameter connector.
// Throws SettingError (Setting::start_value, NAME).
[[nodiscard]] SystemStartValue parse_system_start_value(const System& system, std::string_view assignment);

}  // namespace dualcap::master
