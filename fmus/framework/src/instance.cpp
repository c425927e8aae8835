#include "instance.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "dualcap/fmu/fingerprint.hpp"

namespace dualcap::fmu {

std::string_view to_string(Mode m) {
  switch (m) {
    case Mode::instantiated: return "instantiated";
    case Mode::initialization_mode: return "initializationMode";
    case Mode::step_complete: return "stepComplete";
    case Mode::step_in_progress: return "stepInProgress";
    case Mode::step_failed: return "stepFailed";
    case Mode::step_canceled: return "stepCanceled";
    case Mode::terminated: return "terminated";
    case Mode::error: return "error";
    case Mode::fatal: return "fatal";
  }
  return "?";
}

namespace {

constexpr std::size_t index(LogCategory c) { return static_cast<std::size_t>(c); }

fmi2Status status_of(LogCategory c) {
  switch (c) {
    case LogCategory::events: return fmi2OK;
    case LogCategory::status_warning: return fmi2Warning;
    case LogCategory::status_discard: return fmi2Discard;
    case LogCategory::status_error: return fmi2Error;
    case LogCategory::status_fatal: return fmi2Fatal;
  }
  return fmi2OK;
}

std::string_view type_name(Type t) { return to_string(t); }

// The C++ type a variable of FMI type T is stored as.
template <Type T>
struct Storage;
template <>
struct Storage<Type::real> {
  using type = double;
};
template <>
struct Storage<Type::integer> {
  using type = int;
};
template <>
struct Storage<Type::boolean> {
  using type = bool;
};
template <>
struct Storage<Type::string> {
  using type = std::string;
};

// How many of vr[0], vr[1], ... (at most `limit`) continue vr[0] one by one: vr[0], vr[0]+1, ...
std::size_t ascending_stretch(const fmi2ValueReference vr[], std::size_t limit) {
  std::size_t m = 1;
  while (m < limit && vr[m] == vr[0] + m) ++m;
  return m;
}

void* storage_of(const Variable& v) {
  switch (v.type) {
    case Type::real: return v.real;
    case Type::integer: return v.integer;
    case Type::boolean: return v.boolean;
    case Type::string: return v.string;
  }
  return nullptr;
}

}  // namespace

Instance::Instance(std::string name, const fmi2CallbackFunctions& callbacks, bool logging_on,
                   std::unique_ptr<Model> model, std::string guid, std::string resource_directory)
    : name_(std::move(name)),
      logger_(callbacks.logger),
      environment_(callbacks.componentEnvironment),
      model_(std::move(model)),
      guid_(std::move(guid)),
      guid_hash_(fnv1a64(guid_)),
      resource_directory_(std::move(resource_directory)) {
  // Failures are always reported (a discarded step's reason too: an importer that did not ask
  // for debug logging still has to tell its user why the run ended); the rest follows loggingOn.
  log_enabled_.set(index(LogCategory::status_discard));
  log_enabled_.set(index(LogCategory::status_error));
  log_enabled_.set(index(LogCategory::status_fatal));
  if (logging_on) log_enabled_.set();
  model_->attach_log(this);
  const auto variables = model_->variables();
  slots_.reserve(variables.size());
  for (const Variable& v : variables) {  // check_declarations: vr == index, storage matches type
    slots_.push_back({storage_of(v), v.type, v.is_initial_unknown(), settable_modes(v)});
  }
  for (std::size_t r = slots_.size(); r-- > 1;) {
    const ValueSlot& next = slots_[r];
    ValueSlot& slot = slots_[r - 1];
    if (next.type == slot.type && next.settable_in == slot.settable_in) slot.run = next.run + 1;
  }
}

Instance::~Instance() { model_->attach_log(nullptr); }

bool Instance::enabled(LogCategory category) const noexcept {
  return log_enabled_.test(index(category));
}

void Instance::write(LogCategory category, std::string_view message) noexcept {
  if (logger_ == nullptr || !enabled(category)) return;
  try {
    const std::string text(message);
    // The logger is variadic: our text is an argument, never the format.
    logger_(environment_, name_.c_str(), status_of(category),
            kLogCategoryNames[index(category)].data(), "%s", text.c_str());
  } catch (...) {
  }
}

fmi2Status Instance::bad_call(Call call, std::string_view why) {
  log_error(std::string(rule(call).function) + ": " + std::string(why));
  return fmi2Error;
}

fmi2Status Instance::unsupported(Call call, std::string_view why) { return bad_call(call, why); }

fmi2Status Instance::invalid_parameters(const std::invalid_argument& error) {
  const auto* field = dynamic_cast<const FieldError*>(&error);
  log_error(field != nullptr ? describe_invalid_parameter(*model_, *field)
                             : "invalid parameter: " + std::string(error.what()));
  return fmi2Error;
}

// ---- Logging

fmi2Status Instance::set_debug_logging(bool on, std::size_t n, const fmi2String categories[]) {
  if (n == 0) {
    log_enabled_.set(index(LogCategory::events), on);
    log_enabled_.set(index(LogCategory::status_warning), on);
    log_enabled_.set(index(LogCategory::status_discard), on);
    return fmi2OK;
  }
  if (categories == nullptr) return bad_call(Call::SetDebugLogging, "categories is NULL");
  auto next = log_enabled_;
  for (std::size_t i = 0; i < n; ++i) {
    if (categories[i] == nullptr) return bad_call(Call::SetDebugLogging, "a category is NULL");
    const std::string_view name(categories[i]);
    if (name == kLogAll) {
      if (on) next.set();
      else next.reset();
      continue;
    }
    const auto it = std::find(kLogCategoryNames.begin(), kLogCategoryNames.end(), name);
    if (it == kLogCategoryNames.end()) {
      return bad_call(Call::SetDebugLogging, "unknown log category '" + std::string(name) + "'");
    }
    next.set(static_cast<std::size_t>(it - kLogCategoryNames.begin()), on);
  }
  log_enabled_ = next;
  return fmi2OK;
}

// ---- Life cycle

fmi2Status Instance::setup_experiment(const Experiment& e) {
  if (!std::isfinite(e.start_time)) {
    return bad_call(Call::SetupExperiment, "startTime must be finite (got " + format_real(e.start_time) + ")");
  }
  if (e.tolerance_defined && !(e.tolerance > 0.0 && std::isfinite(e.tolerance))) {
    return bad_call(Call::SetupExperiment, "tolerance must be > 0 (got " + format_real(e.tolerance) + ")");
  }
  if (e.stop_time_defined && !(e.stop_time >= e.start_time)) {
    return bad_call(Call::SetupExperiment, "stopTime " + format_real(e.stop_time) +
                                               " is before startTime " + format_real(e.start_time));
  }
  layer_.experiment = e;
  layer_.time = e.start_time;
  layer_.last_successful_time = e.start_time;
  model_->setup_experiment(e);
  return fmi2OK;
}

fmi2Status Instance::enter_initialization_mode() {
  model_->enter_initialization();
  layer_.mode = Mode::initialization_mode;
  layer_.outputs_stale = true;
  return fmi2OK;
}

bool Instance::parameters_valid() {
  bool ok = true;
  for (const Variable& v : model_->variables()) {
    if (!v.is_parameter()) continue;
    std::string_view why;
    if (v.type == Type::real) {
      const double x = *v.real;
      if (v.check != Check::none && !std::isfinite(x)) why = "must be finite";
      else if (v.check == Check::positive && !(x > 0.0)) why = "must be > 0";
      else if (v.check == Check::non_negative && !(x >= 0.0)) why = "must be >= 0";
      else if (v.min && x < *v.min) why = "is below its min";
      else if (v.max && x > *v.max) why = "is above its max";
    } else if (v.type == Type::integer) {
      const double x = *v.integer;
      if ((v.min && x < *v.min) || (v.max && x > *v.max)) why = "is outside its min..max";
    }
    if (!why.empty()) {
      std::string line = "invalid parameter " + v.name + " = " + value_text(v) + ": " + std::string(why);
      if (v.min) line += " (min " + format_real(*v.min) + ")";
      if (v.max) line += " (max " + format_real(*v.max) + ")";
      log_error(line);
      ok = false;
    }
  }
  return ok;
}

fmi2Status Instance::exit_initialization_mode() {
  if (!parameters_valid()) return fmi2Error;
  try {
    model_->exit_initialization();
  } catch (const std::invalid_argument& e) {
    return invalid_parameters(e);
  }
  layer_.mode = Mode::step_complete;
  layer_.time = layer_.experiment.start_time;
  layer_.last_successful_time = layer_.time;
  layer_.outputs_stale = false;
  if (enabled(LogCategory::events)) write(LogCategory::events, "initialized at t = " + format_real(layer_.time));
  return fmi2OK;
}

fmi2Status Instance::terminate() {
  model_->terminate();
  layer_.mode = Mode::terminated;
  return fmi2OK;
}

fmi2Status Instance::reset() {
  model_->apply_start_values();
  model_->reset();
  layer_ = LayerState{};
  return fmi2OK;
}

// ---- Values

const Variable* Instance::lookup(Call call, fmi2ValueReference vr, Type type) {
  const Variable* v = model_->variable(vr);
  if (v == nullptr) {
    bad_call(call, "unknown value reference " + std::to_string(vr));
    return nullptr;
  }
  if (v->type != type) {
    bad_call(call, v->name + " (vr " + std::to_string(vr) + ") is a " + std::string(type_name(v->type)) +
                       ", not a " + std::string(type_name(type)));
    return nullptr;
  }
  return v;
}

// FMI 2.0 §4.2.4, the variables fmi2SetXXX may write in each state.
ModeMask Instance::settable_modes(const Variable& v) {
  if (v.variability == Variability::constant) return 0;
  ModeMask modes = 0;
  if (v.is_input() || v.initial == Initial::exact || v.initial == Initial::approx) {
    modes |= bit(Mode::instantiated);
  }
  if (v.is_input() || v.initial == Initial::exact) modes |= bit(Mode::initialization_mode);
  if (v.is_input() || (v.is_parameter() && v.variability == Variability::tunable)) {
    modes |= bit(Mode::step_complete);
  }
  return modes;
}

fmi2Status Instance::refuse_set(Call call, const Variable& v) {
  return bad_call(call, v.name + " (vr " + std::to_string(v.vr) + ", causality " +
                            std::string(to_string(v.causality)) + ", variability " +
                            std::string(to_string(v.variability)) + ") cannot be set in state " +
                            std::string(to_string(layer_.mode)));
}

bool Instance::refresh_initial_outputs() {
  if (!parameters_valid()) return false;
  try {
    model_->update_initial_outputs();
  } catch (const std::invalid_argument& e) {
    invalid_parameters(e);
    return false;
  }
  layer_.outputs_stale = false;
  return true;
}

// One state check per call (Instance::guarded); per value one bounds-and-type test against
// the dense slot table, then the copy. A refused value takes the slow path for its message.
template <Type T, class C>
fmi2Status Instance::get_values(Call call, const fmi2ValueReference vr[], std::size_t n, C value[]) {
  using Stored = typename Storage<T>::type;
  if (n == 0) return fmi2OK;
  if (vr == nullptr || value == nullptr) return bad_call(call, "NULL argument");
  const ValueSlot* const slots = slots_.data();
  const std::size_t count = slots_.size();
  if (layer_.mode == Mode::initialization_mode && layer_.outputs_stale) [[unlikely]] {
    // Initialization mode allows get after set: outputs follow the values set so far.
    bool wants_unknown = false;
    for (std::size_t i = 0; i < n; ++i) {
      wants_unknown = wants_unknown || (vr[i] < count && slots[vr[i]].initial_unknown);
    }
    if (wants_unknown && !refresh_initial_outputs()) return fmi2Error;
  }
  for (std::size_t i = 0; i < n;) {
    const fmi2ValueReference r = vr[i];
    if (r >= count || slots[r].type != T) [[unlikely]] {
      lookup(call, r, T);
      return fmi2Error;
    }
    // On through r's run while vr ascends one by one: those slots pass r's test.
    const std::size_t limit = std::min<std::size_t>(n - i, slots[r].run);
    std::size_t j = 0;
    do {
      const Stored& stored = *static_cast<const Stored*>(slots[r + j].storage);
      if constexpr (T == Type::boolean) {
        value[i + j] = stored ? fmi2True : fmi2False;
      } else if constexpr (T == Type::string) {
        value[i + j] = stored.c_str();
      } else {
        value[i + j] = stored;
      }
      ++j;
    } while (j < limit && vr[i + j] == r + j);
    i += j;
  }
  return fmi2OK;
}

template <Type T, class C>
fmi2Status Instance::set_values(Call call, const fmi2ValueReference vr[], std::size_t n,
                                const C value[]) {
  using Stored = typename Storage<T>::type;
  if (n == 0) return fmi2OK;
  if (vr == nullptr || value == nullptr) return bad_call(call, "NULL argument");
  const ValueSlot* const slots = slots_.data();
  const std::size_t count = slots_.size();
  const ModeMask mode = bit(layer_.mode);
  // All or nothing: check every element before writing any.
  for (std::size_t i = 0; i < n;) {
    const fmi2ValueReference r = vr[i];
    if (r >= count || slots[r].type != T) [[unlikely]] {
      lookup(call, r, T);
      return fmi2Error;
    }
    if ((slots[r].settable_in & mode) == 0) [[unlikely]] return refuse_set(call, *model_->variable(r));
    const std::size_t m = ascending_stretch(vr + i, std::min<std::size_t>(n - i, slots[r].run));
    if constexpr (T == Type::string) {
      for (std::size_t j = 0; j < m; ++j) {
        if (value[i + j] == nullptr) return bad_call(call, model_->variable(r + j)->name + ": NULL string");
      }
    }
    i += m;
  }
  for (std::size_t i = 0; i < n; ++i) {
    Stored& stored = *static_cast<Stored*>(slots[vr[i]].storage);
    if constexpr (T == Type::boolean) {
      stored = value[i] != fmi2False;
    } else {
      stored = value[i];
    }
  }
  if (layer_.mode == Mode::instantiated || layer_.mode == Mode::initialization_mode) {
    layer_.outputs_stale = true;
  }
  return fmi2OK;
}

fmi2Status Instance::get_real(const fmi2ValueReference vr[], std::size_t n, fmi2Real value[]) {
  return get_values<Type::real>(Call::GetReal, vr, n, value);
}
fmi2Status Instance::get_integer(const fmi2ValueReference vr[], std::size_t n, fmi2Integer value[]) {
  return get_values<Type::integer>(Call::GetInteger, vr, n, value);
}
fmi2Status Instance::get_boolean(const fmi2ValueReference vr[], std::size_t n, fmi2Boolean value[]) {
  return get_values<Type::boolean>(Call::GetBoolean, vr, n, value);
}
fmi2Status Instance::get_string(const fmi2ValueReference vr[], std::size_t n, fmi2String value[]) {
  return get_values<Type::string>(Call::GetString, vr, n, value);
}
fmi2Status Instance::set_real(const fmi2ValueReference vr[], std::size_t n, const fmi2Real value[]) {
  return set_values<Type::real>(Call::SetReal, vr, n, value);
}
fmi2Status Instance::set_integer(const fmi2ValueReference vr[], std::size_t n,
                                 const fmi2Integer value[]) {
  return set_values<Type::integer>(Call::SetInteger, vr, n, value);
}
fmi2Status Instance::set_boolean(const fmi2ValueReference vr[], std::size_t n,
                                 const fmi2Boolean value[]) {
  return set_values<Type::boolean>(Call::SetBoolean, vr, n, value);
}
fmi2Status Instance::set_string(const fmi2ValueReference vr[], std::size_t n,
                                const fmi2String value[]) {
  return set_values<Type::string>(Call::SetString, vr, n, value);
}

// ---- FMU state

StateBlob* Instance::own_state(fmi2FMUstate state) const noexcept {
  const auto it = std::find_if(states_.begin(), states_.end(),
                               [state](const auto& blob) { return blob.get() == state; });
  return it == states_.end() ? nullptr : it->get();
}

StateBlob* Instance::new_state() {
  states_.push_back(std::make_unique<StateBlob>());
  return states_.back().get();
}

namespace {
constexpr std::string_view kForeignState = "FMUstate was not given out by this instance (or was freed)";
}

fmi2Status Instance::get_fmu_state(fmi2FMUstate* state) {
  if (state == nullptr) return bad_call(Call::GetFMUstate, "FMUstate is NULL");
  StateBlob* blob = nullptr;
  if (*state != nullptr) {  // overwrite a state we gave out
    blob = own_state(*state);
    if (blob == nullptr) return bad_call(Call::GetFMUstate, kForeignState);
  }
  model_->capture_internal_state();
  if (blob == nullptr) blob = new_state();
  write_state(*model_, layer_, guid_hash_, blob->bytes);
  *state = blob;
  return fmi2OK;
}

fmi2Status Instance::set_fmu_state(fmi2FMUstate state) {
  if (state == nullptr) return bad_call(Call::SetFMUstate, "FMUstate is NULL");
  const StateBlob* blob = own_state(state);
  if (blob == nullptr) return bad_call(Call::SetFMUstate, kForeignState);
  check_state(*model_, guid_hash_, blob->bytes);
  layer_ = read_state(*model_, blob->bytes);
  model_->restore_internal_state();
  return fmi2OK;
}

fmi2Status Instance::free_fmu_state(fmi2FMUstate* state) {
  if (state == nullptr) return bad_call(Call::FreeFMUstate, "FMUstate is NULL");
  if (*state == nullptr) return fmi2OK;  // nothing to free
  const auto it = std::find_if(states_.begin(), states_.end(),
                               [&](const auto& blob) { return blob.get() == *state; });
  if (it == states_.end()) return bad_call(Call::FreeFMUstate, kForeignState);
  states_.erase(it);
  *state = nullptr;
  return fmi2OK;
}

fmi2Status Instance::serialized_fmu_state_size(fmi2FMUstate state, std::size_t* size) {
  if (state == nullptr || size == nullptr) return bad_call(Call::SerializedFMUstateSize, "NULL argument");
  const StateBlob* blob = own_state(state);
  if (blob == nullptr) return bad_call(Call::SerializedFMUstateSize, kForeignState);
  *size = blob->bytes.size();
  return fmi2OK;
}

fmi2Status Instance::serialize_fmu_state(fmi2FMUstate state, fmi2Byte bytes[], std::size_t size) {
  if (state == nullptr || bytes == nullptr) return bad_call(Call::SerializeFMUstate, "NULL argument");
  const StateBlob* blob = own_state(state);
  if (blob == nullptr) return bad_call(Call::SerializeFMUstate, kForeignState);
  if (size < blob->bytes.size()) {
    return bad_call(Call::SerializeFMUstate, "buffer of " + std::to_string(size) + " bytes, the state needs " +
                                                 std::to_string(blob->bytes.size()));
  }
  std::memcpy(bytes, blob->bytes.data(), blob->bytes.size());
  return fmi2OK;
}

fmi2Status Instance::deserialize_fmu_state(const fmi2Byte bytes[], std::size_t size,
                                           fmi2FMUstate* state) {
  if (bytes == nullptr || state == nullptr) return bad_call(Call::DeSerializeFMUstate, "NULL argument");
  StateBlob* blob = nullptr;
  if (*state != nullptr) {
    blob = own_state(*state);
    if (blob == nullptr) return bad_call(Call::DeSerializeFMUstate, kForeignState);
  }
  const auto view = std::as_bytes(std::span<const fmi2Byte>(bytes, size)).first(
      check_state(*model_, guid_hash_, std::as_bytes(std::span<const fmi2Byte>(bytes, size))));
  if (blob == nullptr) blob = new_state();
  blob->bytes.assign(view.begin(), view.end());
  *state = blob;
  return fmi2OK;
}

// ---- Stepping

fmi2Status Instance::do_step(double t, double h) {
  if (!std::isfinite(h) || !(h > 0.0)) {
    return bad_call(Call::DoStep, "communicationStepSize must be finite and > 0 (got " + format_real(h) + ")");
  }
  // Masters that count ticks and masters that add steps differ by rounding only.
  const double tolerance = 1e-9 * std::max({1.0, std::abs(t), std::abs(layer_.time)});
  if (!std::isfinite(t) || std::abs(t - layer_.time) > tolerance) {
    return bad_call(Call::DoStep, "currentCommunicationPoint = " + format_real(t) +
                                      " but the FMU is at t = " + format_real(layer_.time));
  }
  const Experiment& e = layer_.experiment;
  if (e.stop_time_defined && t + h > e.stop_time + tolerance) {
    return bad_call(Call::DoStep, "step to " + format_real(t + h) + " goes past stopTime " +
                                      format_real(e.stop_time));
  }
  const StepOutcome outcome = model_->do_step(t, h);
  if (outcome.completed) {
    layer_.time = t + h;
    layer_.last_successful_time = layer_.time;
    layer_.last_step_status = fmi2OK;
    return fmi2OK;
  }
  layer_.time = outcome.reached_time;
  layer_.last_successful_time = outcome.reached_time;
  layer_.terminate_requested = outcome.terminate;
  layer_.last_step_status = fmi2Discard;
  layer_.mode = Mode::step_failed;
  if (enabled(LogCategory::status_discard)) {
    write(LogCategory::status_discard, "fmi2DoStep: step from " + format_real(t) + " ended at " +
                                           format_real(outcome.reached_time) + ": " +
                                           std::string(outcome.reason));
  }
  return fmi2Discard;
}

namespace {

fmi2Status no_such_status(Instance& s, Call call, fmi2StatusKind kind) {
  if (s.enabled(LogCategory::status_discard)) {
    s.write(LogCategory::status_discard, std::string(rule(call).function) + ": status kind " +
                                             std::to_string(static_cast<int>(kind)) +
                                             " is not available from this function");
  }
  return fmi2Discard;
}

}  // namespace

fmi2Status Instance::get_status(fmi2StatusKind kind, fmi2Status* value) {
  if (value == nullptr) return bad_call(Call::GetStatus, "value is NULL");
  if (kind != fmi2DoStepStatus) return no_such_status(*this, Call::GetStatus, kind);
  *value = layer_.last_step_status;  // steps never pend: the status of the last one
  return fmi2OK;
}

fmi2Status Instance::get_real_status(fmi2StatusKind kind, fmi2Real* value) {
  if (value == nullptr) return bad_call(Call::GetRealStatus, "value is NULL");
  if (kind != fmi2LastSuccessfulTime) return no_such_status(*this, Call::GetRealStatus, kind);
  *value = layer_.last_successful_time;
  return fmi2OK;
}

fmi2Status Instance::get_integer_status(fmi2StatusKind kind, fmi2Integer* value) {
  if (value == nullptr) return bad_call(Call::GetIntegerStatus, "value is NULL");
  return no_such_status(*this, Call::GetIntegerStatus, kind);
}

fmi2Status Instance::get_boolean_status(fmi2StatusKind kind, fmi2Boolean* value) {
  if (value == nullptr) return bad_call(Call::GetBooleanStatus, "value is NULL");
  if (kind != fmi2Terminated) return no_such_status(*this, Call::GetBooleanStatus, kind);
  *value = layer_.terminate_requested ? fmi2True : fmi2False;
  return fmi2OK;
}

fmi2Status Instance::get_string_status(fmi2StatusKind kind, fmi2String* value) {
  if (value == nullptr) return bad_call(Call::GetStringStatus, "value is NULL");
  return no_such_status(*this, Call::GetStringStatus, kind);
}

}  // namespace dualcap::fmu
