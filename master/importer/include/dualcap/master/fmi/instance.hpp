// One co-simulation instance (an fmi2Component) of a loaded FMU. Every fmi2 call is wrapped: a
// status other than fmi2OK/fmi2Warning throws FmiCallError naming the instance, the function,
// the status and the FMU's last log message; fmi2Discard from fmi2DoStep throws FmiDiscard.
// Values are accessed by value reference only: names are resolved once, before a run. While a
// call runs it is this thread's FMI call in progress (call_in_progress.hpp).
#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "dualcap/master/fmi/fmi2_abi.hpp"
#include "dualcap/master/fmi/fmu.hpp"

namespace dualcap::master {

struct InstanceOptions {
  bool visible = false;
  // The loggingOn argument of fmi2Instantiate; default: on when the logger's level is debug.
  std::optional<bool> logging_on;
};

class Instance {
 public:
  using ValueReference = fmi2::fmi2ValueReference;

  // fmi2Instantiate. Throws LoadError when it returns NULL (the FMU refused: typically a GUID
  // mismatch between modelDescription.xml and the binary), quoting the FMU's message.
  Instance(std::shared_ptr<const Fmu> fmu, std::string name, const InstanceOptions& options = {});
  // Terminates if still running, then frees the instance (nothing after fmi2Fatal).
  ~Instance();
  Instance(Instance&& other) noexcept;
  Instance& operator=(Instance&&) = delete;
  Instance(const Instance&) = delete;
  Instance& operator=(const Instance&) = delete;

  [[nodiscard]] const std::string& name() const noexcept;
  [[nodiscard]] const Fmu& fmu() const noexcept { return *fmu_; }
  [[nodiscard]] const model::ModelDescription& model() const noexcept { return fmu_->model(); }

  void setup_experiment(double start, std::optional<double> stop, std::optional<double> tolerance);
  void enter_initialization_mode();
  void exit_initialization_mode();
  // Throws FmiDiscard when the FMU could not complete the step.
  void do_step(double current_communication_point, double step_size,
               bool no_set_fmu_state_prior_to_current_point = true);
  void terminate();
  void reset();

  void get_real(std::span<const ValueReference> vr, std::span<fmi2::fmi2Real> values);
  void get_integer(std::span<const ValueReference> vr, std::span<fmi2::fmi2Integer> values);
  void get_boolean(std::span<const ValueReference> vr, std::span<fmi2::fmi2Boolean> values);
  // The strings belong to the FMU and stay valid until the next call on this instance.
  void get_string(std::span<const ValueReference> vr, std::span<fmi2::fmi2String> values);
  void set_real(std::span<const ValueReference> vr, std::span<const fmi2::fmi2Real> values);
  void set_integer(std::span<const ValueReference> vr, std::span<const fmi2::fmi2Integer> values);
  void set_boolean(std::span<const ValueReference> vr, std::span<const fmi2::fmi2Boolean> values);
  void set_string(std::span<const ValueReference> vr, std::span<const fmi2::fmi2String> values);

  // fmi2GetRealStatus(fmi2LastSuccessfulTime), meaningful after a discarded step.
  [[nodiscard]] double last_successful_time();
  // fmi2GetBooleanStatus(fmi2Terminated): the FMU asks to end the simulation.
  [[nodiscard]] bool terminated_by_fmu();

  // The last message the FMU logged with a status other than fmi2OK (empty if none).
  [[nodiscard]] std::string_view last_log_message() const noexcept;

  struct LogContext;  // the componentEnvironment the FMU calls back with

 private:
  enum class Phase { Instantiated, Initialization, Stepping, StepDiscarded, Terminated, Error, Fatal };

  void check(fmi2::fmi2Status status, const char* function) {
    if (status == fmi2::fmi2OK || status == fmi2::fmi2Warning) [[likely]] return;
    fail(status, function);
  }
  [[noreturn]] void fail(fmi2::fmi2Status status, const char* function);
  // function(args...) with the call marked as this thread's FMI call in progress
  // (call_in_progress.hpp), so that an FMU that exits or crashes inside it is named.
  template <typename Function, typename... Args>
  auto call(const char* name, Function function, Args... args) const;
  // call(), then check() of its status under the same name.
  template <typename Function, typename... Args>
  void checked_call(const char* name, Function function, Args... args);
  [[nodiscard]] std::string describe_failure(fmi2::fmi2Status status, const std::string& call) const;

  std::shared_ptr<const Fmu> fmu_;
  const Fmi2Functions* f_ = nullptr;
  std::unique_ptr<LogContext> log_;  // stable address: the FMU keeps a pointer to it
  fmi2::fmi2Component component_ = nullptr;
  Phase phase_ = Phase::Instantiated;
  bool stepped_ = false;  // a step succeeded: a later fmi2Get* failure is not about the parameters
};

}  // namespace dualcap::master
