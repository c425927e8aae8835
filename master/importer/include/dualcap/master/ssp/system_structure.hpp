// The typed content of an SSP 1.0 system structure description (SystemStructure.ssd) and of
// its parameter sets (.ssv), in the subset dualcap runs: one system of FMU components, their
// connectors, the connections between them and parameter bindings. Every item keeps the line
// it came from, so that the checks made later (against the FMUs) can still name it.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "dualcap/master/model/model_description.hpp"

namespace dualcap::master::ssp {

// SSP 1.0 section 5.3.4; InOut is parsed only to be refused.
enum class ConnectorKind { Input, Output, Parameter, CalculatedParameter, InOut };

[[nodiscard]] std::string_view to_string(ConnectorKind kind) noexcept;

struct Unit {
  std::string name;
  model::BaseUnit base;
  int line = 0;
};

struct Connector {
  std::string name;
  ConnectorKind kind = ConnectorKind::Input;
  std::optional<model::VariableType> type;  // from ssc:Real ... ssc:Enumeration, when given
  std::string unit;                         // ssc:Real unit="...", may be empty
  int line = 0;
};

// One ssv:Parameter: the value stays text until the variable it binds is known.
struct ParameterValue {
  std::string name;
  model::VariableType type = model::VariableType::Real;
  std::string value;
  std::string unit;  // ssv:Real unit="...", may be empty
  int line = 0;
};

struct ParameterSet {
  std::string name;
  std::string source;  // label for messages: the .ssv file, or the .ssd for an inline set
  std::vector<ParameterValue> parameters;
  std::vector<Unit> units;
};

struct ParameterBinding {
  std::string prefix;          // prepended to every parameter name (SSP 1.0 section 5.6.1)
  std::string source;          // the source attribute as written; empty for inline values
  std::filesystem::path file;  // the .ssv read, resolved against the .ssd's directory; empty inline
  ParameterSet values;
  int line = 0;
};

struct Component {
  std::string name;
  std::string source;               // as written in the .ssd
  std::filesystem::path fmu;        // resolved against the .ssd's directory
  std::vector<Connector> connectors;
  std::vector<ParameterBinding> bindings;
  int line = 0;
};

struct Endpoint {
  std::optional<std::string> element;  // absent: a connector of the system itself
  std::string connector;
};

struct Connection {
  Endpoint start;
  Endpoint end;
  int line = 0;
};

// Our own annotation (type "org.dualcap.cosimulation") on ssd:DefaultExperiment: how to step
// the system when the command line does not say.
struct CoSimulationHints {
  std::optional<double> step_size;
  std::optional<std::string> algorithm;  // "gauss-seidel" or "jacobi"
};

struct SystemStructure {
  std::string source;                // the .ssd, for messages ("capture.ssp:SystemStructure.ssd")
  std::filesystem::path directory;   // where relative sources are resolved
  std::string name;                  // ssd:SystemStructureDescription name
  std::string system_name;           // ssd:System name
  std::vector<Component> components;
  std::vector<Connector> connectors;  // of the system itself
  std::vector<Connection> connections;
  std::vector<ParameterBinding> bindings;  // of the system: names are component.variable
  std::vector<Unit> units;
  std::optional<double> start_time;
  std::optional<double> stop_time;
  CoSimulationHints hints;

  [[nodiscard]] const Component* find_component(std::string_view name) const;
  // Every file the system reads besides the .ssd: the components' FMUs and the parameter sets
  // bound to the system or to a component (an output may not name one of them).
  [[nodiscard]] std::vector<std::filesystem::path> files() const;
  [[nodiscard]] const Unit* find_unit(std::string_view name) const;
};

}  // namespace dualcap::master::ssp
