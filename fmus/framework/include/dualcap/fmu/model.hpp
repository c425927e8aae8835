// Base class of every unit: it declares its variables once, in its constructor, and supplies
// the physics through a few hooks. The layer (one implementation of the FMI 2.0 entry points)
// owns the calling sequence, dispatch by value reference, logging and the FMU state.
#pragma once

#include <array>
#include <cstddef>
#include <initializer_list>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "dualcap/field_error.hpp"
#include "dualcap/fmu/variable.hpp"

namespace dualcap::fmu {

struct DefaultExperiment {
  double start_time = 0.0;
  double stop_time = 1.0;
  double tolerance = 1e-6;
  double step_size = 1e-3;  // preferred communication step
};

struct ModelInfo {
  std::string model_name;
  std::string model_identifier;  // C identifier; name of the shared object
  std::string description;
  std::string author = "dualcap";
  std::string version = "0.1.0";
  DefaultExperiment default_experiment;
};

// Co-Simulation capabilities: properties of the layer, the same for every unit.
struct Capabilities {
  bool can_handle_variable_communication_step_size = true;
  bool can_interpolate_inputs = false;
  int max_output_derivative_order = 0;
  bool can_run_asynchronuously = false;  // sic, the standard's spelling
  bool can_be_instantiated_only_once_per_process = false;
  bool can_not_use_memory_management_functions = true;  // we allocate with C++, not the callbacks
  bool can_get_and_set_fmu_state = true;
  bool can_serialize_fmu_state = true;
  bool provides_directional_derivative = false;
};
inline constexpr Capabilities kCapabilities{};

// LogCategories (declared in the XML in this order; "logAll" is a shorthand for all of them).
enum class LogCategory : std::uint8_t {
  events,
  status_warning,
  status_discard,
  status_error,
  status_fatal,
};
inline constexpr std::array<std::string_view, 5> kLogCategoryNames{
    "logEvents", "logStatusWarning", "logStatusDiscard", "logStatusError", "logStatusFatal"};
inline constexpr std::array<std::string_view, 5> kLogCategoryDescriptions{
    "Mode changes, impacts, phase changes and other events of the model",
    "Messages with status fmi2Warning",
    "Messages with status fmi2Discard (a step ended early)",
    "Messages with status fmi2Error (bad calls, bad parameters, failed steps)",
    "Messages with status fmi2Fatal"};
inline constexpr std::string_view kLogAll = "logAll";

class LogSink {
 public:
  virtual bool enabled(LogCategory category) const noexcept = 0;
  virtual void write(LogCategory category, std::string_view message) noexcept = 0;

 protected:
  ~LogSink() = default;
};

struct Experiment {
  bool tolerance_defined = false;
  double tolerance = 0.0;
  double start_time = 0.0;
  bool stop_time_defined = false;
  double stop_time = 0.0;
};

struct StepOutcome {
  bool completed = true;     // false: the step ended at reached_time (fmi2Discard)
  double reached_time = 0.0;
  bool terminate = false;    // the model asks the master to end the simulation
  std::string_view reason;   // why the step ended early; text owned by the model

  static StepOutcome complete(double end_time) { return {true, end_time, false, {}}; }
  static StepOutcome partial(double reached, std::string_view why, bool terminate = false) {
    return {false, reached, terminate, why};
  }
};

class Model;

// Returned by the declaration functions to add the optional attributes.
class VariableBuilder {
 public:
  VariableBuilder(Model& model, ValueReference vr) : model_(&model), vr_(vr) {}
  VariableBuilder& min(double v);
  VariableBuilder& max(double v);
  VariableBuilder& check(Check c);
  VariableBuilder& variability(Variability v);
  VariableBuilder& library_field(std::string_view field);
  VariableBuilder& depends_on(std::span<const ValueReference> inputs);
  VariableBuilder& depends_on(std::initializer_list<ValueReference> inputs) {
    return depends_on(std::span<const ValueReference>(inputs.begin(), inputs.size()));
  }
  ValueReference vr() const { return vr_; }
  operator ValueReference() const { return vr_; }  // NOLINT: a builder stands for its variable

 private:
  Variable& var();
  Model* model_;
  ValueReference vr_;
};

class Model {
 public:
  explicit Model(ModelInfo info);
  virtual ~Model();
  Model(const Model&) = delete;
  Model& operator=(const Model&) = delete;

  const ModelInfo& info() const { return info_; }
  std::span<const Variable> variables() const { return variables_; }
  // O(1): a value reference is the index in the table.
  const Variable* variable(ValueReference vr) const {
    return vr < variables_.size() ? &variables_[vr] : nullptr;
  }
  const Variable* find(std::string_view name) const;  // linear; for tools and tests, not per step

  // Throws std::logic_error if the declarations break a rule of the standard (duplicate or
  // malformed name, unknown unit, start where none is allowed, dependency on a non-input...).
  void check_declarations() const;

  // ---- Hooks the layer calls; std::invalid_argument from them means bad parameters.
  virtual void setup_experiment(const Experiment&) {}
  virtual void enter_initialization() {}
  // Initialization mode: compute the outputs from the current parameters and inputs.
  virtual void update_initial_outputs() = 0;
  // Validates the parameters, builds the physics, computes the outputs at the start time.
  virtual void exit_initialization() = 0;
  // Advances from `time` to `time + step` with the inputs as set; allocates nothing.
  virtual StepOutcome do_step(double time, double step) = 0;
  virtual void terminate() {}
  // Back to the state after construction; the layer has already restored the start values.
  virtual void reset() = 0;
  // FMU state: the model's internal plain-data state, bound with bind_internal_state().
  virtual void capture_internal_state() {}  // refresh the bound struct before it is copied out
  virtual void restore_internal_state() {}  // the bound struct and all variables were copied in
  std::span<std::byte> internal_state() { return internal_state_; }
  std::span<const std::byte> internal_state() const { return internal_state_; }

  // Writes every start value into its variable (outputs without start: zero).
  void apply_start_values();
  void attach_log(LogSink* sink) { log_ = sink; }

 protected:
  // ---- Declarations: the value reference is the declaration order.
  VariableBuilder parameter(std::string name, double& value, double start, std::string unit,
                            std::string description);
  VariableBuilder parameter(std::string name, int& value, int start, std::string description);
  VariableBuilder parameter(std::string name, bool& value, bool start, std::string description);
  VariableBuilder parameter(std::string name, std::string& value, std::string start,
                            std::string description);
  VariableBuilder input(std::string name, double& value, double start, std::string unit,
                        std::string description);
  VariableBuilder input(std::string name, int& value, int start, std::string description);
  VariableBuilder input(std::string name, bool& value, bool start, std::string description);
  // Real outputs are continuous unless .variability(Variability::discrete) says otherwise.
  VariableBuilder output(std::string name, double& value, std::string unit,
                         std::string description);
  VariableBuilder output(std::string name, int& value, std::string description);
  VariableBuilder output(std::string name, bool& value, std::string description);

  template <class Pod>
  void bind_internal_state(Pod& pod) {
    static_assert(std::is_trivially_copyable_v<Pod>, "the FMU state is copied byte by byte");
    internal_state_ = std::as_writable_bytes(std::span<Pod, 1>(&pod, 1));
  }

  bool logging(LogCategory category) const { return log_ != nullptr && log_->enabled(category); }
  void log(LogCategory category, std::string_view message) const {
    if (logging(category)) log_->write(category, message);
  }

 private:
  friend class VariableBuilder;
  VariableBuilder add(Variable v);

  ModelInfo info_;
  std::vector<Variable> variables_;
  std::span<std::byte> internal_state_;
  LogSink* log_ = nullptr;
};

// Defined once per shared object (the unit's unit.cpp): the model this FMU instantiates.
std::unique_ptr<Model> create_unit_model();

// "invalid parameter arm2.link3.mass = -1: arms[1].links[2].mass must be finite and > 0 (got -1)"
// from a library's typed rejection: the FMI variable whose library_field is the error's field.
std::string describe_invalid_parameter(const Model& model, const FieldError& error);

// "arm1.q[2]" from ("arm1.q", 2): the structured name of an array element (1-based).
std::string indexed(std::string_view name, int index);

// The value of a variable as text, for log lines (shortest round-trip form for Reals).
std::string value_text(const Variable& v);

}  // namespace dualcap::fmu
