// The pieces of a checked system: its components (an FMU each, with the start values its
// parameter bindings give), the connectors of the system itself, and the couplings - the
// connections of the .ssd, oriented from the value's source to the input it drives.
#pragma once

#include <cstddef>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "dualcap/master/fmi/fmu.hpp"
#include "dualcap/master/input/start_values.hpp"
#include "dualcap/master/model/model_description.hpp"
#include "dualcap/master/ssp/system_structure.hpp"

namespace dualcap::master {

// A variable of a component, or (component == kSystem) a connector of the system itself.
struct Port {
  static constexpr std::size_t kSystem = std::numeric_limits<std::size_t>::max();
  std::size_t component = kSystem;
  std::size_t index = 0;  // into ModelDescription::variables, or into System::connectors()

  [[nodiscard]] bool is_system() const noexcept { return component == kSystem; }
  friend bool operator==(const Port&, const Port&) = default;
};

struct SystemComponent {
  std::string name;
  std::shared_ptr<const Fmu> fmu;
  std::vector<StartValue> start_values;  // from the parameter bindings, one per variable
  // Some output depends directly on an input (ModelStructure Outputs dependencies): the unit
  // computes that output in its step from the inputs set before it (sample and hold).
  bool direct_feedthrough = false;
  int line = 0;

  [[nodiscard]] const model::ModelDescription& model() const noexcept { return fmu->model(); }
};

// A connector of the system itself: inputs and parameters are sources with a value (from the
// system's parameter bindings or --set; default 0, false or ""), outputs expose a component's
// output under the connector's name.
struct SystemConnector {
  std::string name;
  ssp::ConnectorKind kind = ssp::ConnectorKind::Input;
  model::VariableType type = model::VariableType::Real;
  std::string unit;
  model::Value value;
  int line = 0;
};

struct Coupling {
  Port from;  // a component output or calculated parameter, or a system input or parameter
  Port to;    // a component input, or a system output
  int line = 0;  // of the ssd:Connection
};

}  // namespace dualcap::master
