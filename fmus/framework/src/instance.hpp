// One FMU instance: the calling-sequence state machine, value-reference dispatch, logging
// through the importer's logger, and the FMU state. An fmi2Component points at one of these.
// Nothing here is shared between instances.
#pragma once

#include <bitset>
#include <cstdint>
#include <exception>
#include <memory>
#include <new>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "call_rules.hpp"
#include "dualcap/fmi2/fmi2_types.h"
#include "dualcap/fmu/model.hpp"
#include "fmu_state.hpp"

namespace dualcap::fmu {

class Instance final : public LogSink {
 public:
  Instance(std::string name, const fmi2CallbackFunctions& callbacks, bool logging_on,
           std::unique_ptr<Model> model, std::string guid, std::string resource_directory);
  ~Instance();
  Instance(const Instance&) = delete;
  Instance& operator=(const Instance&) = delete;

  // LogSink: what the model and the layer log goes to the importer's logger.
  bool enabled(LogCategory category) const noexcept override;
  void write(LogCategory category, std::string_view message) noexcept override;
  void log_error(std::string_view message) noexcept { write(LogCategory::status_error, message); }

  // Every entry point runs through here: checks the calling sequence, runs `op`, never lets an
  // exception out, and moves to the error or fatal state when `op` ends with that status.
  template <class Op>
  fmi2Status guarded(Call call, Op&& op) noexcept;

  Mode mode() const { return layer_.mode; }

  fmi2Status set_debug_logging(bool on, std::size_t n, const fmi2String categories[]);
  fmi2Status setup_experiment(const Experiment& e);
  fmi2Status enter_initialization_mode();
  fmi2Status exit_initialization_mode();
  fmi2Status terminate();
  fmi2Status reset();

  fmi2Status get_real(const fmi2ValueReference vr[], std::size_t n, fmi2Real value[]);
  fmi2Status get_integer(const fmi2ValueReference vr[], std::size_t n, fmi2Integer value[]);
  fmi2Status get_boolean(const fmi2ValueReference vr[], std::size_t n, fmi2Boolean value[]);
  fmi2Status get_string(const fmi2ValueReference vr[], std::size_t n, fmi2String value[]);
  fmi2Status set_real(const fmi2ValueReference vr[], std::size_t n, const fmi2Real value[]);
  fmi2Status set_integer(const fmi2ValueReference vr[], std::size_t n, const fmi2Integer value[]);
  fmi2Status set_boolean(const fmi2ValueReference vr[], std::size_t n, const fmi2Boolean value[]);
  fmi2Status set_string(const fmi2ValueReference vr[], std::size_t n, const fmi2String value[]);

  fmi2Status get_fmu_state(fmi2FMUstate* state);
  fmi2Status set_fmu_state(fmi2FMUstate state);
  fmi2Status free_fmu_state(fmi2FMUstate* state);
  fmi2Status serialized_fmu_state_size(fmi2FMUstate state, std::size_t* size);
  fmi2Status serialize_fmu_state(fmi2FMUstate state, fmi2Byte bytes[], std::size_t size);
  fmi2Status deserialize_fmu_state(const fmi2Byte bytes[], std::size_t size, fmi2FMUstate* state);

  fmi2Status unsupported(Call call, std::string_view why);
  fmi2Status do_step(double t, double h);
  fmi2Status get_status(fmi2StatusKind kind, fmi2Status* value);
  fmi2Status get_real_status(fmi2StatusKind kind, fmi2Real* value);
  fmi2Status get_integer_status(fmi2StatusKind kind, fmi2Integer* value);
  fmi2Status get_boolean_status(fmi2StatusKind kind, fmi2Boolean* value);
  fmi2Status get_string_status(fmi2StatusKind kind, fmi2String* value);

 private:
  template <Type T, class C>
  fmi2Status get_values(Call call, const fmi2ValueReference vr[], std::size_t n, C value[]);
  template <Type T, class C>
  fmi2Status set_values(Call call, const fmi2ValueReference vr[], std::size_t n, const C value[]);
  // The slow path of a refused value reference: logs why (unknown, or of another type).
  const Variable* lookup(Call call, fmi2ValueReference vr, Type type);
  fmi2Status refuse_set(Call call, const Variable& v);
  // FMI 2.0 §4.2.4: the states in which fmi2SetXXX may write v.
  static ModeMask settable_modes(const Variable& v);
  bool refresh_initial_outputs();
  bool parameters_valid();
  // The FMU states this instance gave out and not yet freed: a handle that is not one of them
  // (freed twice, another instance's, garbage) is refused instead of dereferenced. Freed with
  // the instance, as fmi2FreeInstance frees everything the FMU allocated.
  StateBlob* own_state(fmi2FMUstate state) const noexcept;
  StateBlob* new_state();
  fmi2Status bad_call(Call call, std::string_view why);
  fmi2Status invalid_parameters(const std::invalid_argument& error);

  std::string name_;
  fmi2CallbackLogger logger_;
  fmi2ComponentEnvironment environment_;
  std::bitset<kLogCategoryNames.size()> log_enabled_;
  std::unique_ptr<Model> model_;
  std::string guid_;
  std::uint64_t guid_hash_;
  std::string resource_directory_;
  LayerState layer_;
  std::vector<std::unique_ptr<StateBlob>> states_;

  // What the get/set paths need of a variable, indexed by value reference: 16 bytes per
  // value instead of a whole Variable (names, units, optionals), so a call of n values reads
  // n compact entries and one branch each. Built once from the declarations, which never
  // change after the model's constructor; the Variable stays the source for messages.
  struct ValueSlot {
    void* storage = nullptr;   // the Variable's real/integer/boolean/string pointer
    Type type = Type::real;
    bool initial_unknown = false;
    ModeMask settable_in = 0;  // the modes in which fmi2Set may write it
    // Slots r .. r+run-1 share this slot's type and settable_in: a call whose value references
    // ascend through them needs the checks of the first only.
    std::uint32_t run = 1;
  };
  std::vector<ValueSlot> slots_;
};

template <class Op>
fmi2Status Instance::guarded(Call call, Op&& op) noexcept {
  const CallRule& r = rule(call);
  if (layer_.mode == Mode::fatal) return fmi2Fatal;  // fmi2Fatal latches
  if ((r.allowed & bit(layer_.mode)) == 0) {
    try {
      log_error(std::string(r.function) + ": illegal call sequence: not allowed in state " +
                std::string(to_string(layer_.mode)));
    } catch (...) {
    }
    layer_.mode = Mode::error;
    return fmi2Error;
  }
  fmi2Status status = fmi2Error;
  try {
    status = op();
  } catch (const std::bad_alloc&) {
    write(LogCategory::status_fatal, "out of memory");
    status = fmi2Fatal;
  } catch (const std::exception& e) {  // std::invalid_argument: bad parameters or arguments
    try {
      log_error(std::string(r.function) + ": " + e.what());
    } catch (...) {
    }
    status = fmi2Error;
  } catch (...) {
    log_error("unknown exception");
    status = fmi2Error;
  }
  if (status == fmi2Fatal) {
    layer_.mode = Mode::fatal;
  } else if (status == fmi2Error) {
    layer_.mode = Mode::error;
  }
  return status;
}

}  // namespace dualcap::fmu
