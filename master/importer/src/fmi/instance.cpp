#include "dualcap/master/fmi/instance.hpp"

#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <utility>

#include "dualcap/master/fmi/call_in_progress.hpp"
#include "dualcap/master/fmi/errors.hpp"
#include "dualcap/master/io/signal_cleanup.hpp"
#include "dualcap/master/model/value_text.hpp"

namespace dualcap::master {

constinit thread_local FmiCall t_fmi_call{};

struct Instance::LogContext {
  Logger logger;
  std::string name;
  FmuIdentity identity;  // name and the FMU's model identifier, for the crash report
  fmi2::fmi2CallbackFunctions callbacks{};
  std::array<char, 2048> scratch{};
  std::array<char, 2048> last_error{};
  std::size_t last_error_length = 0;
};

template <typename Function, typename... Args>
auto Instance::call(const char* name, Function function, Args... args) const {
  const FmiCallScope in_call(log_->identity, name);
  return function(args...);
}

template <typename Function, typename... Args>
void Instance::checked_call(const char* name, Function function, Args... args) {
  check(call(name, function, args...), name);
}

namespace {

extern "C" void log_from_fmu(fmi2::fmi2ComponentEnvironment environment, fmi2::fmi2String,
                             fmi2::fmi2Status status, fmi2::fmi2String category,
                             fmi2::fmi2String message, ...) {
  auto* log = static_cast<Instance::LogContext*>(environment);
  if (log == nullptr || message == nullptr) return;
  const LogLevel level = level_of(status);
  // Problems are always kept, for the error report; the rest is formatted only when shown.
  const bool problem = status != fmi2::fmi2OK && status != fmi2::fmi2Pending;
  if (!problem && !log->logger.enabled(level)) return;
  std::va_list arguments;
  va_start(arguments, message);
  const int written = std::vsnprintf(log->scratch.data(), log->scratch.size(), message, arguments);
  va_end(arguments);
  if (written < 0) return;
  std::size_t length = std::min(static_cast<std::size_t>(written), log->scratch.size() - 1);
  while (length > 0 && (log->scratch[length - 1] == '\n' || log->scratch[length - 1] == '\r')) --length;
  const std::string_view text(log->scratch.data(), length);
  if (problem) {
    std::copy(text.begin(), text.end(), log->last_error.begin());
    log->last_error_length = length;
  }
  log->logger.log({level, log->name, category != nullptr ? category : "", text});
}

extern "C" void* allocate_for_fmu(std::size_t count, std::size_t size) { return std::calloc(count, size); }
extern "C" void free_for_fmu(void* pointer) { std::free(pointer); }

template <typename T>
void check_sizes(std::span<const fmi2::fmi2ValueReference> vr, std::span<T> values, const char* function) {
  if (vr.size() != values.size()) {
    throw std::invalid_argument(std::string(function) + ": " + std::to_string(vr.size()) +
                                " value references but " + std::to_string(values.size()) + " values");
  }
}

}  // namespace

Instance::Instance(std::shared_ptr<const Fmu> fmu, std::string name, const InstanceOptions& options)
    : fmu_(std::move(fmu)), f_(&fmu_->functions()), log_(std::make_unique<LogContext>()) {
  log_->logger = fmu_->logger();
  log_->name = std::move(name);
  log_->identity = {log_->name.c_str(), fmu_->co_simulation().model_identifier.c_str()};
  // The handlers that report an exit or a crash inside this instance's calls; usually already
  // installed by the TempDir the FMU was unpacked into.
  (void)SignalCleanup::install();
  log_->callbacks = {log_from_fmu, allocate_for_fmu, free_for_fmu, nullptr, log_.get()};
  const auto& cs = fmu_->co_simulation();
  if (fmu_->acquire_instance_slot() > 1 && cs.can_be_instantiated_only_once_per_process) {
    fmu_->release_instance_slot();
    throw LoadError(fmu_->file().string() + ": cannot create instance \"" + log_->name +
                    "\": the FMU can be instantiated only once per process");
  }
  const bool logging_on = options.logging_on.value_or(fmu_->logger().level() == LogLevel::Debug);
  component_ = call("fmi2Instantiate", f_->instantiate, log_->name.c_str(), fmi2::fmi2CoSimulation,
                    fmu_->model().guid.c_str(), fmu_->resource_uri().c_str(), &log_->callbacks,
                    options.visible ? fmi2::fmi2True : fmi2::fmi2False, logging_on ? fmi2::fmi2True : fmi2::fmi2False);
  if (component_ == nullptr) {
    fmu_->release_instance_slot();
    const auto message = last_log_message();
    throw LoadError(fmu_->file().string() + ": fmi2Instantiate returned NULL for instance \"" + log_->name +
                    "\": the FMU refused to instantiate (a GUID mismatch between modelDescription.xml, guid=\"" +
                    fmu_->model().guid + "\", and the binary is the usual cause); " +
                    (message.empty() ? std::string("it logged no message")
                                     : "its message: \"" + std::string(message) + "\""));
  }
}

Instance::Instance(Instance&& other) noexcept
    : fmu_(std::move(other.fmu_)),
      f_(other.f_),
      log_(std::move(other.log_)),
      component_(std::exchange(other.component_, nullptr)),
      phase_(other.phase_),
      stepped_(other.stepped_) {}

Instance::~Instance() {
  if (component_ == nullptr) return;
  // After fmi2Fatal the standard allows no further call at all: the instance is abandoned.
  if (phase_ == Phase::Fatal) return;
  if (phase_ == Phase::Stepping || phase_ == Phase::StepDiscarded) {
    (void)call("fmi2Terminate", f_->terminate, component_);
  }
  call("fmi2FreeInstance", f_->freeInstance, component_);
  fmu_->release_instance_slot();
}

const std::string& Instance::name() const noexcept { return log_->name; }

std::string_view Instance::last_log_message() const noexcept {
  return {log_->last_error.data(), log_->last_error_length};
}

std::string Instance::describe_failure(fmi2::fmi2Status status, const std::string& call) const {
  const auto message = last_log_message();
  // An FMU may check its parameters only when the master first reads a value (in or right after
  // initialization): the failing fmi2Get* is then where the error surfaced, not what it is about.
  if (!stepped_ && call.starts_with("fmi2Get") && !message.empty()) {
    return "instance \"" + log_->name + "\" refused its parameters or start values: \"" + std::string(message) +
           "\" (reported before the first step, when " + call + " returned " + to_string(status) + ")";
  }
  return "instance \"" + log_->name + "\": " + call + " returned " + to_string(status) +
         (message.empty() ? std::string(" (the FMU logged no message)")
                          : ": \"" + std::string(message) + "\"");
}

void Instance::fail(fmi2::fmi2Status status, const char* function) {
  phase_ = status == fmi2::fmi2Fatal ? Phase::Fatal : Phase::Error;
  throw FmiCallError(describe_failure(status, function), function, status);
}

void Instance::setup_experiment(double start, std::optional<double> stop, std::optional<double> tolerance) {
  checked_call("fmi2SetupExperiment", f_->setupExperiment, component_, tolerance ? fmi2::fmi2True : fmi2::fmi2False,
               tolerance.value_or(0.0), start, stop ? fmi2::fmi2True : fmi2::fmi2False, stop.value_or(0.0));
}

void Instance::enter_initialization_mode() {
  checked_call("fmi2EnterInitializationMode", f_->enterInitializationMode, component_);
  phase_ = Phase::Initialization;
}

void Instance::exit_initialization_mode() {
  checked_call("fmi2ExitInitializationMode", f_->exitInitializationMode, component_);
  phase_ = Phase::Stepping;
}

void Instance::do_step(double current_communication_point, double step_size,
                       bool no_set_fmu_state_prior_to_current_point) {
  const auto status = call("fmi2DoStep", f_->doStep, component_, current_communication_point, step_size,
                           no_set_fmu_state_prior_to_current_point ? fmi2::fmi2True : fmi2::fmi2False);
  if (status == fmi2::fmi2OK || status == fmi2::fmi2Warning) [[likely]] {
    stepped_ = true;
    return;
  }
  const std::string what = "fmi2DoStep(t=" + model::to_text(current_communication_point) +
                           ", h=" + model::to_text(step_size) + ")";
  if (status != fmi2::fmi2Discard) {
    phase_ = status == fmi2::fmi2Fatal ? Phase::Fatal : Phase::Error;
    throw FmiCallError(describe_failure(status, what), "fmi2DoStep", status);
  }
  phase_ = Phase::StepDiscarded;
  std::string detail = describe_failure(status, what);
  double last = current_communication_point;
  if (call("fmi2GetRealStatus", f_->getRealStatus, component_, fmi2::fmi2LastSuccessfulTime, &last) == fmi2::fmi2OK) {
    detail += "; last successful time " + model::to_text(last);
  }
  fmi2::fmi2Boolean terminated = fmi2::fmi2False;
  const auto asked = call("fmi2GetBooleanStatus", f_->getBooleanStatus, component_, fmi2::fmi2Terminated, &terminated);
  if (asked == fmi2::fmi2OK && terminated) {
    detail += "; the FMU asks to end the simulation";
  }
  throw FmiDiscard(detail, "fmi2DoStep", last);
}

void Instance::terminate() {
  checked_call("fmi2Terminate", f_->terminate, component_);
  phase_ = Phase::Terminated;
}

void Instance::reset() {
  checked_call("fmi2Reset", f_->reset, component_);
  phase_ = Phase::Instantiated;
}

void Instance::get_real(std::span<const ValueReference> vr, std::span<fmi2::fmi2Real> values) {
  check_sizes(vr, values, "fmi2GetReal");
  checked_call("fmi2GetReal", f_->getReal, component_, vr.data(), vr.size(), values.data());
}
void Instance::get_integer(std::span<const ValueReference> vr, std::span<fmi2::fmi2Integer> values) {
  check_sizes(vr, values, "fmi2GetInteger");
  checked_call("fmi2GetInteger", f_->getInteger, component_, vr.data(), vr.size(), values.data());
}
void Instance::get_boolean(std::span<const ValueReference> vr, std::span<fmi2::fmi2Boolean> values) {
  check_sizes(vr, values, "fmi2GetBoolean");
  checked_call("fmi2GetBoolean", f_->getBoolean, component_, vr.data(), vr.size(), values.data());
}
void Instance::get_string(std::span<const ValueReference> vr, std::span<fmi2::fmi2String> values) {
  check_sizes(vr, values, "fmi2GetString");
  checked_call("fmi2GetString", f_->getString, component_, vr.data(), vr.size(), values.data());
}
void Instance::set_real(std::span<const ValueReference> vr, std::span<const fmi2::fmi2Real> values) {
  check_sizes(vr, values, "fmi2SetReal");
  checked_call("fmi2SetReal", f_->setReal, component_, vr.data(), vr.size(), values.data());
}
void Instance::set_integer(std::span<const ValueReference> vr, std::span<const fmi2::fmi2Integer> values) {
  check_sizes(vr, values, "fmi2SetInteger");
  checked_call("fmi2SetInteger", f_->setInteger, component_, vr.data(), vr.size(), values.data());
}
void Instance::set_boolean(std::span<const ValueReference> vr, std::span<const fmi2::fmi2Boolean> values) {
  check_sizes(vr, values, "fmi2SetBoolean");
  checked_call("fmi2SetBoolean", f_->setBoolean, component_, vr.data(), vr.size(), values.data());
}
void Instance::set_string(std::span<const ValueReference> vr, std::span<const fmi2::fmi2String> values) {
  check_sizes(vr, values, "fmi2SetString");
  checked_call("fmi2SetString", f_->setString, component_, vr.data(), vr.size(), values.data());
}

double Instance::last_successful_time() {
  double time = 0.0;
  checked_call("fmi2GetRealStatus", f_->getRealStatus, component_, fmi2::fmi2LastSuccessfulTime, &time);
  return time;
}

bool Instance::terminated_by_fmu() {
  fmi2::fmi2Boolean terminated = fmi2::fmi2False;
  checked_call("fmi2GetBooleanStatus", f_->getBooleanStatus, component_, fmi2::fmi2Terminated, &terminated);
  return terminated != fmi2::fmi2False;
}

}  // namespace dualcap::master
