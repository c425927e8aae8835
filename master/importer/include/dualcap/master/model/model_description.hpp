// The typed content of an FMI 2.0 modelDescription.xml (FMI 2.0.5 chapter 2.2), as the master
// uses it: variables with all their attributes, units, type definitions, the default experiment,
// the co-simulation capabilities and the ModelStructure with its dependencies.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace dualcap::master::model {

using ValueReference = std::uint32_t;  // fmi2ValueReference

enum class VariableType { Real, Integer, Boolean, String, Enumeration };
enum class Causality { Parameter, CalculatedParameter, Input, Output, Local, Independent };
enum class Variability { Constant, Fixed, Tunable, Discrete, Continuous };
enum class Initial { Exact, Approx, Calculated };
enum class DependencyKind { Dependent, Constant, Fixed, Tunable, Discrete };

[[nodiscard]] std::string_view to_string(VariableType) noexcept;
[[nodiscard]] std::string_view to_string(Causality) noexcept;
[[nodiscard]] std::string_view to_string(Variability) noexcept;
[[nodiscard]] std::string_view to_string(Initial) noexcept;
[[nodiscard]] std::string_view to_string(DependencyKind) noexcept;

// A value of one variable: double for Real, int32 for Integer and Enumeration, bool for
// Boolean, std::string for String.
using Value = std::variant<double, std::int32_t, bool, std::string>;

struct BaseUnit {
  // SI exponents (FMI 2.0.5 section 2.2.2)
  int kg = 0, m = 0, s = 0, A = 0, K = 0, mol = 0, cd = 0, rad = 0;
  double factor = 1.0;
  double offset = 0.0;
};

struct DisplayUnit {
  std::string name;
  double factor = 1.0;
  double offset = 0.0;
};

struct Unit {
  std::string name;
  std::optional<BaseUnit> base_unit;
  std::vector<DisplayUnit> display_units;
};

struct EnumerationItem {
  std::string name;
  std::int32_t value = 0;
  std::string description;
};

struct SimpleType {
  std::string name;
  std::string description;
  VariableType type = VariableType::Real;
  std::string quantity;
  std::string unit;
  std::string display_unit;
  bool relative_quantity = false;
  bool unbounded = false;
  std::optional<double> min, max, nominal;
  std::vector<EnumerationItem> items;  // Enumeration only
};

struct LogCategory {
  std::string name;
  std::string description;
};

struct DefaultExperiment {
  std::optional<double> start_time, stop_time, tolerance, step_size;
};

struct CoSimulationCapabilities {
  std::string model_identifier;
  bool needs_execution_tool = false;
  bool can_handle_variable_communication_step_size = false;
  bool can_interpolate_inputs = false;
  unsigned max_output_derivative_order = 0;
  bool can_run_asynchronuously = false;  // sic, the standard's spelling
  bool can_be_instantiated_only_once_per_process = false;
  bool can_not_use_memory_management_functions = false;
  bool can_get_and_set_fmu_state = false;
  bool can_serialize_fmu_state = false;
  bool provides_directional_derivative = false;
};

struct ScalarVariable {
  std::string name;
  ValueReference value_reference = 0;
  VariableType type = VariableType::Real;
  Causality causality = Causality::Local;
  Variability variability = Variability::Continuous;
  std::optional<Initial> initial;  // as declared; see effective_initial()
  std::string description;
  std::optional<Value> start;
  std::string declared_type;  // name of a SimpleType, may be empty
  // Effective attributes: the variable's own, else its declared type's.
  std::string quantity;
  std::string unit;
  std::string display_unit;
  bool relative_quantity = false;
  bool unbounded = false;
  std::optional<double> min, max, nominal;
  std::optional<std::size_t> derivative;  // Real: 0-based index of the variable it is the derivative of
  bool reinit = false;
  bool can_handle_multiple_set_per_time_instant = true;
  int line = 0;  // in modelDescription.xml, for messages

  // The initial attribute with the standard's defaults filled in (FMI 2.0.5 section 2.2.7,
  // the table of causality x variability); nullopt where initial is not defined (inputs,
  // the independent variable).
  [[nodiscard]] std::optional<Initial> effective_initial() const noexcept;
};

// One entry of Outputs, Derivatives or InitialUnknowns.
struct Unknown {
  std::size_t variable = 0;  // 0-based index into ModelDescription::variables
  // 0-based indices of the knowns it depends on; nullopt when the attribute is absent, which
  // means "may depend on all knowns".
  std::optional<std::vector<std::size_t>> dependencies;
  std::vector<DependencyKind> dependency_kinds;  // empty, or one per dependency
  int line = 0;
};

struct ModelStructure {
  std::vector<Unknown> outputs;
  std::vector<Unknown> derivatives;
  std::vector<Unknown> initial_unknowns;
};

struct ModelDescription {
  std::string fmi_version;
  std::string model_name;
  std::string guid;
  std::string description;
  std::string author;
  std::string version;
  std::string copyright;
  std::string license;
  std::string generation_tool;
  std::string generation_date_and_time;
  std::string variable_naming_convention = "flat";
  std::size_t number_of_event_indicators = 0;

  std::optional<std::string> model_exchange_identifier;  // set when a ModelExchange element exists
  std::optional<CoSimulationCapabilities> co_simulation;
  std::vector<Unit> units;
  std::vector<SimpleType> type_definitions;
  std::vector<LogCategory> log_categories;
  DefaultExperiment default_experiment;
  std::vector<ScalarVariable> variables;
  ModelStructure model_structure;

  // Index into `variables` by name; filled by the parser (call index_names() after editing
  // `variables` by hand). Used to resolve names once, before a run, never per step.
  std::map<std::string, std::size_t, std::less<>> index_by_name;

  void index_names();
  [[nodiscard]] const ScalarVariable* find(std::string_view name) const;
  [[nodiscard]] std::optional<std::size_t> index_of(std::string_view name) const;
  [[nodiscard]] const SimpleType* find_type(std::string_view name) const;
};

}  // namespace dualcap::master::model
