// Misuse of our FMUs: for many seeds, a random sequence of FMI calls on each packaged
// unit — every entry point, value references in and out of range, NULL where the API takes a
// pointer, NaN and infinite values, FMU states freed twice, truncated and corrupted serialized
// states. The expected status of each call comes from the standard's state machine
// (call_sequence_model.hpp) and the argument rules, computed here independently of the FMU:
// illegal calls and bad arguments return fmi2Error and log why, after fmi2Fatal nothing but
// fmi2Error/fmi2Fatal comes back, and fmi2FreeInstance is safe in every state. ASan (the
// sanitizer stage) turns any invalid access inside the FMU into a failure of this test.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "call_sequence_model.hpp"
#include "importer.hpp"

namespace dualcap::robustness {
namespace {

using test::LoadedFmu;

constexpr int kSeeds = 200;
constexpr int kCallsPerSeed = 200;

// ---- What the model description says about a variable, for the set rules of §4.2.4
struct Var {
  fmi2ValueReference vr;
  std::string type, causality, variability, initial;
};

// FMI 2.0 Table "initial" defaults (§2.2.7) when the attribute is absent.
std::string effective_initial(const test::ScalarVariable& v) {
  if (!v.initial.empty()) return v.initial;
  if (v.causality == "parameter") return "exact";
  if (v.causality == "calculatedParameter" || v.causality == "output" || v.causality == "local") {
    return v.variability == "constant" ? "exact" : "calculated";
  }
  return "";  // input, independent: no initial
}

bool settable(const Var& v, State s) {
  if (v.variability == "constant") return false;
  const bool input = v.causality == "input";
  switch (s) {
    case State::instantiated: return input || v.initial == "exact" || v.initial == "approx";
    case State::initialization_mode: return input || v.initial == "exact";
    case State::step_complete: return input || (v.causality == "parameter" && v.variability == "tunable");
    default: return false;
  }
}

// ---- The reference model of one instance
struct Snapshot {
  State state = State::instantiated;
  std::optional<double> time = 0.0;  // nullopt: not predictable (after a discarded step)
  double start = 0.0;
  std::optional<double> stop;
};

struct HeldState {
  fmi2FMUstate handle;
  Snapshot snapshot;
};

struct Buffer {
  std::vector<fmi2Byte> bytes;
  Snapshot snapshot;
};

// Counts the logger calls with status fmi2Error/fmi2Fatal: every refused call must say why.
struct LogCounter {
  int errors = 0;
  int total = 0;
  static void logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status,
                     fmi2String category, fmi2String message, ...) {
    auto* self = static_cast<LogCounter*>(env);
    // The FMU must hand over a valid instance name, category and format.
    EXPECT_NE(instance, nullptr);
    EXPECT_NE(category, nullptr);
    EXPECT_NE(message, nullptr);
    if (message != nullptr) {
      char text[512];
      va_list args;
      va_start(args, message);
      std::vsnprintf(text, sizeof text, message, args);
      va_end(args);
    }
    ++self->total;
    if (status == fmi2Error || status == fmi2Fatal) ++self->errors;
  }
};

void* allocate(size_t n, size_t size) { return std::calloc(n, size); }
void release(void* p) { std::free(p); }

struct Tally {
  long calls = 0, refused = 0, illegal = 0, null_component = 0, instantiate_refused = 0, steps_ok = 0,
       discards = 0;
  std::map<std::string, long> per_function;
};

class RandomSession {
 public:
  RandomSession(const LoadedFmu& fmu, const std::vector<Var>& vars, std::uint64_t seed, Tally& tally)
      : fmu_(fmu),
        f_(fmu.lib()),
        vars_(vars),
        rng_(seed),
        tally_(tally),
        with_logger_(std::bernoulli_distribution(0.8)(rng_)),  // a logger is optional in practice
        callbacks_{with_logger_ ? &LogCounter::logger : nullptr, allocate, release, nullptr, &log_} {}

  void run() {
    refused_instantiations();
    c_ = f_.Instantiate("random", fmi2CoSimulation, fmu_.md().guid.c_str(), fmu_.resource_uri().c_str(),
                        &callbacks_, fmi2False, coin(0.5) ? fmi2True : fmi2False);
    ASSERT_NE(c_, nullptr);
    for (int i = 0; i < kCallsPerSeed && !::testing::Test::HasFatalFailure(); ++i) one_call(i);
    if (model_.state != State::fatal) {
      for (auto& held : states_) {
        EXPECT_EQ(f_.FreeFMUstate(c_, &held.handle), fmi2OK);
      }
    }
    // Always safe, in whatever state the sequence left the instance; the FMU frees the states
    // it gave out and we did not free (ASan's leak check sees it otherwise).
    f_.FreeInstance(c_);
    f_.FreeInstance(nullptr);
  }

 private:
  bool coin(double p) { return std::bernoulli_distribution(p)(rng_); }
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }
  template <class T>
  const T& pick_of(const std::vector<T>& v) { return v[static_cast<std::size_t>(pick(static_cast<int>(v.size())))]; }

  void refused_instantiations() {
    fmi2CallbackFunctions cb{&LogCounter::logger, allocate, release, nullptr, &log_};
    const std::string guid = fmu_.md().guid;
    const std::string wrong_guid = "{00000000-0000-0000-0000-000000000000}";
    switch (pick(6)) {
      case 0: expect_refused(f_.Instantiate(nullptr, fmi2CoSimulation, guid.c_str(), "", &cb, fmi2False, fmi2False)); break;
      case 1: expect_refused(f_.Instantiate("", fmi2CoSimulation, guid.c_str(), "", &cb, fmi2False, fmi2False)); break;
      case 2: expect_refused(f_.Instantiate("me", fmi2ModelExchange, guid.c_str(), "", &cb, fmi2False, fmi2False)); break;
      case 3: expect_refused(f_.Instantiate("guid", fmi2CoSimulation, wrong_guid.c_str(), "", &cb, fmi2False, fmi2False)); break;
      case 4: expect_refused(f_.Instantiate("null-guid", fmi2CoSimulation, nullptr, "", &cb, fmi2False, fmi2False)); break;
      default: expect_refused(f_.Instantiate("no-callbacks", fmi2CoSimulation, guid.c_str(), "", nullptr, fmi2False, fmi2False)); break;
    }
  }
  void expect_refused(fmi2Component c) {
    EXPECT_EQ(c, nullptr);
    if (c != nullptr) f_.FreeInstance(c);
    ++tally_.instantiate_refused;
  }

  // ---- Random arguments
  fmi2ValueReference max_vr() const {
    fmi2ValueReference m = 0;
    for (const Var& v : vars_) m = std::max(m, v.vr);
    return m;
  }
  const Var* var_of(fmi2ValueReference vr, const std::string& type) const {
    for (const Var& v : vars_) {
      if (v.vr == vr && v.type == type) return &v;
    }
    return nullptr;
  }
  // For a set, mostly a variable the state lets us set: the refusals stay a minority and the
  // sequence goes on.
  fmi2ValueReference random_vr(const std::string& type, bool for_set = false) {
    std::vector<fmi2ValueReference> same, other, can_set;
    for (const Var& v : vars_) {
      (v.type == type ? same : other).push_back(v.vr);
      if (v.type == type && settable(v, model_.state)) can_set.push_back(v.vr);
    }
    if (for_set && !can_set.empty() && coin(0.7)) return pick_of(can_set);
    const int roll = pick(40);
    if (roll < 36 && !same.empty()) return pick_of(same);
    if (roll < 38 && !other.empty()) return pick_of(other);
    if (roll < 39) return max_vr() + 1 + static_cast<fmi2ValueReference>(pick(1000));
    return std::numeric_limits<fmi2ValueReference>::max();
  }
  double random_real() {
    switch (pick(20)) {
      case 0: return std::numeric_limits<double>::quiet_NaN();
      case 1: return std::numeric_limits<double>::infinity();
      case 2: return -1e300;
      case 3: return 0.0;
      default: return std::normal_distribution<double>(0.0, 1.0)(rng_);
    }
  }

  // ---- The checks of one call
  void expect(Fn fn, fmi2Status got, std::initializer_list<fmi2Status> acceptable, const char* why) {
    ++tally_.calls;
    ++tally_.per_function[std::string(name(fn))];
    const bool ok = std::find(acceptable.begin(), acceptable.end(), got) != acceptable.end();
    EXPECT_TRUE(ok) << name(fn) << " returned " << got << " in state " << static_cast<int>(model_.state)
                    << " (" << why << "), call " << call_index_;
  }

  // Advances the reference model with the status the FMU returned, the way §4.2.4 says.
  void after(fmi2Status got) {
    if (got == fmi2Error) {
      ++tally_.refused;
      if (callbacks_.logger != nullptr && errors_logged_) {
        EXPECT_GT(log_.errors, errors_before_) << "fmi2Error without an error message, call " << call_index_;
      }
      model_.state = State::error;
    } else if (got == fmi2Fatal) {
      model_.state = State::fatal;
    }
  }

  void one_call(int index) {
    call_index_ = index;
    errors_before_ = log_.errors;
    const Fn fn = next_function();
    if (coin(0.03)) {  // no instance at all
      ++tally_.null_component;
      expect(fn, call_without_instance(fn), {fmi2Error}, "NULL component");
      return;
    }
    if (model_.state == State::fatal) {
      const fmi2Status got = call(fn, /*legal=*/false);
      expect(fn, got, {fmi2Error, fmi2Fatal}, "after fmi2Fatal");
      return;
    }
    const bool legal = allowed(fn, model_.state);
    const fmi2Status got = call(fn, legal);
    if (fn == Fn::DoStep && legal) {
      tally_.steps_ok += got == fmi2OK ? 1 : 0;
      tally_.discards += got == fmi2Discard ? 1 : 0;
    }
    if (!legal) {
      ++tally_.illegal;
      expect(fn, got, {fmi2Error}, "illegal in this state");
      after(got);
    }
  }

  // Half the calls are drawn from what the state allows, so that sequences get past the
  // first refusal and reach initialization, stepping, discards and the FMU states; the other
  // half from every entry point.
  Fn next_function() {
    const Fn any = static_cast<Fn>(pick(static_cast<int>(Fn::count)));
    if (model_.state == State::fatal || coin(0.4)) return any;
    if (coin(0.3)) {  // the call that moves the life cycle on
      switch (model_.state) {
        case State::instantiated: return Fn::EnterInitializationMode;
        case State::initialization_mode: return Fn::ExitInitializationMode;
        case State::step_complete: return Fn::DoStep;
        default: return Fn::Reset;
      }
    }
    std::vector<Fn> legal;
    for (int f = 0; f < static_cast<int>(Fn::count); ++f) {
      if (allowed(static_cast<Fn>(f), model_.state) && !bound_to_fail(static_cast<Fn>(f))) {
        legal.push_back(static_cast<Fn>(f));
      }
    }
    return legal.empty() ? any : pick_of(legal);
  }

  // Calls that cannot succeed now (a capability we lack, no state held, no variable of the
  // type): left to the uniform half, so that they do not end every sequence in the error state.
  bool bound_to_fail(Fn fn) const {
    const auto has_type = [&](const char* type) {
      return std::any_of(vars_.begin(), vars_.end(), [&](const Var& v) { return v.type == type; });
    };
    switch (fn) {
      case Fn::GetDirectionalDerivative:
      case Fn::SetRealInputDerivatives:
      case Fn::GetRealOutputDerivatives:
      case Fn::CancelStep: return true;
      case Fn::SetFMUstate:
      case Fn::FreeFMUstate:
      case Fn::SerializedFMUstateSize:
      case Fn::SerializeFMUstate: return states_.empty();
      case Fn::DeSerializeFMUstate: return buffers_.empty();
      case Fn::GetBoolean:
      case Fn::SetBoolean: return !has_type("Boolean");
      case Fn::GetString:
      case Fn::SetString: return !has_type("String");
      case Fn::GetInteger:
      case Fn::SetInteger: return !has_type("Integer");
      default: return false;
    }
  }

  fmi2Status call_without_instance(Fn fn) {
    fmi2Real r = 0;
    fmi2Integer n = 0;
    fmi2Boolean b = 0;
    fmi2String s = nullptr;
    fmi2Status st = fmi2OK;
    fmi2FMUstate state = nullptr;
    std::size_t size = 0;
    const fmi2ValueReference vr = 0;
    switch (fn) {
      case Fn::SetDebugLogging: return f_.SetDebugLogging(nullptr, fmi2True, 0, nullptr);
      case Fn::SetupExperiment: return f_.SetupExperiment(nullptr, fmi2False, 0, 0, fmi2False, 0);
      case Fn::EnterInitializationMode: return f_.EnterInitializationMode(nullptr);
      case Fn::ExitInitializationMode: return f_.ExitInitializationMode(nullptr);
      case Fn::Terminate: return f_.Terminate(nullptr);
      case Fn::Reset: return f_.Reset(nullptr);
      case Fn::GetReal: return f_.GetReal(nullptr, &vr, 1, &r);
      case Fn::GetInteger: return f_.GetInteger(nullptr, &vr, 1, &n);
      case Fn::GetBoolean: return f_.GetBoolean(nullptr, &vr, 1, &b);
      case Fn::GetString: return f_.GetString(nullptr, &vr, 1, &s);
      case Fn::SetReal: return f_.SetReal(nullptr, &vr, 1, &r);
      case Fn::SetInteger: return f_.SetInteger(nullptr, &vr, 1, &n);
      case Fn::SetBoolean: return f_.SetBoolean(nullptr, &vr, 1, &b);
      case Fn::SetString: return f_.SetString(nullptr, &vr, 1, &s);
      case Fn::GetFMUstate: return f_.GetFMUstate(nullptr, &state);
      case Fn::SetFMUstate: return f_.SetFMUstate(nullptr, state);
      case Fn::FreeFMUstate: return f_.FreeFMUstate(nullptr, &state);
      case Fn::SerializedFMUstateSize: return f_.SerializedFMUstateSize(nullptr, state, &size);
      case Fn::SerializeFMUstate: return f_.SerializeFMUstate(nullptr, state, nullptr, 0);
      case Fn::DeSerializeFMUstate: return f_.DeSerializeFMUstate(nullptr, nullptr, 0, &state);
      case Fn::GetDirectionalDerivative: return f_.GetDirectionalDerivative(nullptr, &vr, 1, &vr, 1, &r, &r);
      case Fn::SetRealInputDerivatives: return f_.SetRealInputDerivatives(nullptr, &vr, 1, &n, &r);
      case Fn::GetRealOutputDerivatives: return f_.GetRealOutputDerivatives(nullptr, &vr, 1, &n, &r);
      case Fn::DoStep: return f_.DoStep(nullptr, 0.0, 1e-3, fmi2True);
      case Fn::CancelStep: return f_.CancelStep(nullptr);
      case Fn::GetStatus: return f_.GetStatus(nullptr, fmi2DoStepStatus, &st);
      case Fn::GetRealStatus: return f_.GetRealStatus(nullptr, fmi2LastSuccessfulTime, &r);
      case Fn::GetIntegerStatus: return f_.GetIntegerStatus(nullptr, fmi2DoStepStatus, &n);
      case Fn::GetBooleanStatus: return f_.GetBooleanStatus(nullptr, fmi2Terminated, &b);
      case Fn::GetStringStatus: return f_.GetStringStatus(nullptr, fmi2PendingStatus, &s);
      case Fn::count: break;
    }
    return fmi2Error;
  }

  // Makes the call with random arguments; when `legal`, checks its status against the
  // argument rules and advances the model (illegal calls are checked by the caller).
  fmi2Status call(Fn fn, bool legal) {
    switch (fn) {
      case Fn::SetDebugLogging: return set_debug_logging(legal);
      case Fn::SetupExperiment: return setup_experiment(legal);
      case Fn::EnterInitializationMode: {
        const fmi2Status got = f_.EnterInitializationMode(c_);
        if (legal) {
          expect(fn, got, {fmi2OK}, "legal");
          if (got == fmi2OK) model_.state = State::initialization_mode;
          after(got);
        }
        return got;
      }
      case Fn::ExitInitializationMode: {
        const fmi2Status got = f_.ExitInitializationMode(c_);
        if (legal) {
          // Random parameters (NaN, out of range) make it fail: with fmi2Error and a message.
          expect(fn, got, {fmi2OK, fmi2Error}, "legal, parameters random");
          if (got == fmi2OK) {
            model_.state = State::step_complete;
            model_.time = model_.start;
          }
          after(got);
        }
        return got;
      }
      case Fn::Terminate: {
        const fmi2Status got = f_.Terminate(c_);
        if (legal) {
          expect(fn, got, {fmi2OK}, "legal");
          if (got == fmi2OK) model_.state = State::terminated;
          after(got);
        }
        return got;
      }
      case Fn::Reset: {
        const fmi2Status got = f_.Reset(c_);
        if (legal) {
          expect(fn, got, {fmi2OK}, "legal");
          if (got == fmi2OK) model_ = Snapshot{};
          after(got);
        }
        return got;
      }
      case Fn::GetReal: return get_values<fmi2Real>(fn, "Real", legal, f_.GetReal);
      case Fn::GetInteger: return get_values<fmi2Integer>(fn, "Integer", legal, f_.GetInteger);
      case Fn::GetBoolean: return get_values<fmi2Boolean>(fn, "Boolean", legal, f_.GetBoolean);
      case Fn::GetString: return get_values<fmi2String>(fn, "String", legal, f_.GetString);
      case Fn::SetReal: return set_values<fmi2Real>(fn, "Real", legal, f_.SetReal);
      case Fn::SetInteger: return set_values<fmi2Integer>(fn, "Integer", legal, f_.SetInteger);
      case Fn::SetBoolean: return set_values<fmi2Boolean>(fn, "Boolean", legal, f_.SetBoolean);
      case Fn::SetString: return set_values<fmi2String>(fn, "String", legal, f_.SetString);
      case Fn::GetFMUstate: return get_fmu_state(legal);
      case Fn::SetFMUstate: return set_fmu_state(legal);
      case Fn::FreeFMUstate: return free_fmu_state(legal);
      case Fn::SerializedFMUstateSize: return serialized_size(legal);
      case Fn::SerializeFMUstate: return serialize(legal);
      case Fn::DeSerializeFMUstate: return deserialize(legal);
      case Fn::GetDirectionalDerivative: {
        fmi2ValueReference u = random_vr("Real"), k = random_vr("Real");
        fmi2Real dk = 1.0, du = 0.0;
        const fmi2Status got = f_.GetDirectionalDerivative(c_, &u, 1, &k, 1, &dk, &du);
        if (legal) {  // providesDirectionalDerivative="false" (checked in the fixture)
          expect(fn, got, {fmi2Error}, "not provided");
          after(got);
        }
        return got;
      }
      case Fn::SetRealInputDerivatives:
      case Fn::GetRealOutputDerivatives: {
        fmi2ValueReference vr = random_vr("Real");
        fmi2Integer order = 1;
        fmi2Real value = 0.0;
        const std::size_t n = static_cast<std::size_t>(pick(2));
        const fmi2Status got = fn == Fn::SetRealInputDerivatives
                                   ? f_.SetRealInputDerivatives(c_, &vr, n, &order, &value)
                                   : f_.GetRealOutputDerivatives(c_, &vr, n, &order, &value);
        if (legal) {  // canInterpolateInputs="false", maxOutputDerivativeOrder="0"
          if (n == 0) expect(fn, got, {fmi2OK}, "nothing asked");
          else expect(fn, got, {fmi2Error}, "capability not provided");
          after(got);
        }
        return got;
      }
      case Fn::DoStep: return do_step(legal);
      case Fn::CancelStep: return f_.CancelStep(c_);  // never legal: no step is ever pending
      case Fn::GetStatus:
      case Fn::GetRealStatus:
      case Fn::GetIntegerStatus:
      case Fn::GetBooleanStatus:
      case Fn::GetStringStatus: return get_status(fn, legal);
      case Fn::count: break;
    }
    return fmi2Error;
  }

  fmi2Status set_debug_logging(bool legal) {
    std::vector<fmi2String> categories;
    bool bad = false;
    const int n = pick(3);
    for (int i = 0; i < n; ++i) {
      switch (pick(6)) {
        case 0: categories.push_back(nullptr); bad = true; break;
        case 1: categories.push_back("logNoSuchCategory"); bad = true; break;
        default:
          if (fmu_.md().log_categories.empty()) {
            categories.push_back("logNoSuchCategory");
            bad = true;
          } else {
            categories.push_back(pick_of(fmu_.md().log_categories).c_str());
          }
      }
    }
    const bool null_array = n > 0 && coin(0.1);
    const bool on = coin(0.5);
    const fmi2Status got = f_.SetDebugLogging(c_, on ? fmi2True : fmi2False, categories.size(),
                                              null_array ? nullptr : categories.data());
    if (legal) {
      expect(Fn::SetDebugLogging, got, {(bad || null_array) ? fmi2Error : fmi2OK}, "categories");
      if (got == fmi2OK) {
        // Whether refusals must still log: switched off by name, or by "all off" (n = 0).
        const bool names_errors = std::any_of(categories.begin(), categories.end(), [](fmi2String c) {
          return c != nullptr && (std::string(c) == "logStatusError" || std::string(c) == "logAll");
        });
        if (!on && (n == 0 || names_errors)) errors_logged_ = false;
        if (on && names_errors) errors_logged_ = true;
      }
      after(got);
    }
    return got;
  }

  fmi2Status setup_experiment(bool legal) {
    const double starts[] = {0.0, 1.5, -2.0, std::numeric_limits<double>::quiet_NaN(),
                             std::numeric_limits<double>::infinity()};
    const double start = starts[pick(5)];
    const bool tolerance_defined = coin(0.5);
    const double tolerances[] = {1e-6, 0.0, -1.0, std::numeric_limits<double>::quiet_NaN()};
    const double tolerance = tolerances[pick(4)];
    const bool stop_defined = coin(0.5);
    const double spans[] = {0.005, 0.05, 1.0, -1.0, std::numeric_limits<double>::quiet_NaN()};
    const double stop = start + spans[pick(5)];
    const fmi2Status got = f_.SetupExperiment(c_, tolerance_defined, tolerance, start, stop_defined, stop);
    if (legal) {
      const bool bad_time = !std::isfinite(start) || (stop_defined && !(stop >= start));
      const bool odd_tolerance = tolerance_defined && !(tolerance > 0.0);
      if (bad_time) expect(Fn::SetupExperiment, got, {fmi2Error}, "start/stop");
      else if (odd_tolerance) expect(Fn::SetupExperiment, got, {fmi2OK, fmi2Error}, "tolerance <= 0");
      else expect(Fn::SetupExperiment, got, {fmi2OK}, "valid experiment");
      if (got == fmi2OK) {
        model_.start = start;
        model_.time = start;
        model_.stop = stop_defined ? std::optional<double>(stop) : std::nullopt;
      }
      after(got);
    }
    return got;
  }

  // vr and value arrays: NULL sometimes, references in and out of range.
  struct Refs {
    std::vector<fmi2ValueReference> vr;
    bool null_vr = false, null_values = false;
  };
  Refs random_refs(const std::string& type, bool for_set = false) {
    Refs r;
    const int n = pick(4);
    for (int i = 0; i < n; ++i) r.vr.push_back(random_vr(type, for_set));
    r.null_vr = n > 0 && coin(0.04);
    r.null_values = n > 0 && coin(0.04);
    return r;
  }

  template <class T, class Fp>
  fmi2Status get_values(Fn fn, const std::string& type, bool legal, Fp* get) {
    const Refs r = random_refs(type);
    std::vector<T> values(r.vr.size());
    const fmi2Status got = get(c_, r.null_vr ? nullptr : r.vr.data(), r.vr.size(),
                               r.null_values ? nullptr : values.data());
    if (legal) {
      const bool unknown = std::any_of(r.vr.begin(), r.vr.end(),
                                       [&](fmi2ValueReference vr) { return var_of(vr, type) == nullptr; });
      if (r.null_vr || r.null_values || unknown) {
        expect(fn, got, {fmi2Error}, "NULL or unknown value reference");
      } else if (model_.state == State::initialization_mode) {
        expect(fn, got, {fmi2OK, fmi2Error}, "initial outputs from random parameters");
      } else {
        expect(fn, got, {fmi2OK}, "valid references");
      }
      if constexpr (std::is_same_v<T, fmi2String>) {
        if (got == fmi2OK) {
          for (fmi2String s : values) EXPECT_NE(s, nullptr);
        }
      }
      after(got);
    }
    return got;
  }

  template <class T, class Fp>
  fmi2Status set_values(Fn fn, const std::string& type, bool legal, Fp* set) {
    const Refs r = random_refs(type, /*for_set=*/true);
    std::vector<T> values;
    bool null_string = false;
    for (std::size_t i = 0; i < r.vr.size(); ++i) {
      if constexpr (std::is_same_v<T, fmi2Real>) {
        values.push_back(random_real());
      } else if constexpr (std::is_same_v<T, fmi2Integer>) {
        values.push_back(std::uniform_int_distribution<fmi2Integer>(-3, 10)(rng_));
      } else if constexpr (std::is_same_v<T, fmi2Boolean>) {
        values.push_back(pick(3));  // 2: any non-zero is true
      } else {
        const bool null = coin(0.2);
        null_string = null_string || null;
        values.push_back(null ? nullptr : "text");
      }
    }
    const fmi2Status got = set(c_, r.null_vr ? nullptr : r.vr.data(), r.vr.size(),
                               r.null_values ? nullptr : values.data());
    if (legal) {
      bool refused = r.null_vr || r.null_values || null_string;
      for (fmi2ValueReference vr : r.vr) {
        const Var* v = var_of(vr, type);
        refused = refused || v == nullptr || !settable(*v, model_.state);
      }
      expect(fn, got, {refused ? fmi2Error : fmi2OK}, "references, settability, NULL");
      after(got);
    }
    return got;
  }

  // ---- FMU states
  std::optional<std::size_t> held_index(fmi2FMUstate h) const {
    for (std::size_t i = 0; i < states_.size(); ++i) {
      if (states_[i].handle == h) return i;
    }
    return std::nullopt;
  }
  // A freed handle whose address is not live again (the allocator may reuse it).
  std::optional<fmi2FMUstate> stale_handle() {
    std::vector<fmi2FMUstate> stale;
    for (fmi2FMUstate h : freed_) {
      if (!held_index(h)) stale.push_back(h);
    }
    if (stale.empty()) return std::nullopt;
    return pick_of(stale);
  }
  void note_new_handle(fmi2FMUstate h, const Snapshot& s) {
    if (auto i = held_index(h)) {
      states_[*i].snapshot = s;
    } else {
      states_.push_back({h, s});
    }
    freed_.erase(std::remove(freed_.begin(), freed_.end(), h), freed_.end());
  }
  void forget_handle(fmi2FMUstate h) {
    if (auto i = held_index(h)) states_.erase(states_.begin() + static_cast<std::ptrdiff_t>(*i));
    freed_.push_back(h);
  }

  fmi2Status get_fmu_state(bool legal) {
    const int roll = pick(10);
    fmi2FMUstate state = nullptr;
    if (roll == 0) {
      const fmi2Status got = f_.GetFMUstate(c_, nullptr);
      if (legal) expect(Fn::GetFMUstate, got, {fmi2Error}, "NULL FMUstate*"), after(got);
      return got;
    }
    const bool overwrite = roll < 4 && !states_.empty();
    if (overwrite) state = pick_of(states_).handle;
    const fmi2Status got = f_.GetFMUstate(c_, &state);
    if (legal) {
      expect(Fn::GetFMUstate, got, {fmi2OK}, overwrite ? "overwrite a held state" : "new state");
      if (got == fmi2OK) {
        EXPECT_NE(state, nullptr);
        if (state != nullptr) note_new_handle(state, model_);
      }
      after(got);
    }
    return got;
  }

  fmi2Status set_fmu_state(bool legal) {
    const int roll = pick(10);
    std::optional<HeldState> chosen;
    fmi2FMUstate handle = nullptr;
    bool must_refuse = true;
    if (roll < 7 && !states_.empty()) {
      chosen = pick_of(states_);
      handle = chosen->handle;
      must_refuse = false;
    } else if (auto stale = stale_handle(); stale && roll < 9) {
      handle = *stale;  // freed before: refused, not dereferenced
    }
    const fmi2Status got = f_.SetFMUstate(c_, handle);
    if (legal) {
      expect(Fn::SetFMUstate, got, {must_refuse ? fmi2Error : fmi2OK}, "held / NULL / freed state");
      if (got == fmi2OK && chosen) model_ = chosen->snapshot;
      after(got);
    }
    return got;
  }

  fmi2Status free_fmu_state(bool legal) {
    const int roll = pick(10);
    if (roll == 0) {
      const fmi2Status got = f_.FreeFMUstate(c_, nullptr);
      if (legal) expect(Fn::FreeFMUstate, got, {fmi2Error}, "NULL FMUstate*"), after(got);
      return got;
    }
    fmi2FMUstate handle = nullptr;
    fmi2Status want = fmi2OK;  // *FMUstate == NULL: nothing to free
    if (roll < 7 && !states_.empty()) {
      handle = pick_of(states_).handle;
    } else if (auto stale = stale_handle(); stale && roll < 9) {
      handle = *stale;
      want = fmi2Error;  // freed twice
    }
    const fmi2FMUstate before = handle;
    const fmi2Status got = f_.FreeFMUstate(c_, &handle);
    if (legal) {
      expect(Fn::FreeFMUstate, got, {want}, "held / NULL / freed state");
      if (got == fmi2OK && before != nullptr) {
        EXPECT_EQ(handle, nullptr) << "fmi2FreeFMUstate must set *FMUstate to NULL";
        forget_handle(before);
      }
      after(got);
    }
    return got;
  }

  fmi2Status serialized_size(bool legal) {
    const bool null_size = coin(0.1);
    const bool have = !states_.empty() && coin(0.9);
    const fmi2FMUstate handle = have ? pick_of(states_).handle : nullptr;
    std::size_t size = 0;
    const fmi2Status got = f_.SerializedFMUstateSize(c_, handle, null_size ? nullptr : &size);
    if (legal) {
      expect(Fn::SerializedFMUstateSize, got, {(null_size || !have) ? fmi2Error : fmi2OK}, "size");
      if (got == fmi2OK) {
        EXPECT_GT(size, 0u);
      }
      after(got);
    }
    return got;
  }

  fmi2Status serialize(bool legal) {
    if (states_.empty() || coin(0.05)) {
      std::vector<fmi2Byte> buffer(16);
      const fmi2Status got = f_.SerializeFMUstate(c_, nullptr, buffer.data(), buffer.size());
      if (legal) expect(Fn::SerializeFMUstate, got, {fmi2Error}, "NULL state"), after(got);
      return got;
    }
    const HeldState held = pick_of(states_);
    std::size_t size = 0;
    // The size comes from the FMU in a call of its own (not counted: not a random call).
    if (f_.SerializedFMUstateSize(c_, held.handle, &size) != fmi2OK) {
      const fmi2Status got = f_.SerializeFMUstate(c_, held.handle, nullptr, 0);
      if (legal) expect(Fn::SerializeFMUstate, got, {fmi2Error}, "NULL buffer"), after(got);
      return got;
    }
    const int roll = pick(10);
    const std::size_t given = roll == 0 ? size - 1 : size + (roll == 1 ? 1 : 0);
    std::vector<fmi2Byte> buffer(given + 1);
    const bool null_buffer = roll == 2;
    const fmi2Status got = f_.SerializeFMUstate(c_, held.handle, null_buffer ? nullptr : buffer.data(), given);
    if (legal) {
      expect(Fn::SerializeFMUstate, got, {(roll == 0 || null_buffer) ? fmi2Error : fmi2OK}, "buffer size");
      if (got == fmi2OK) {
        buffer.resize(size);
        buffers_.push_back({std::move(buffer), held.snapshot});
      }
      after(got);
    }
    return got;
  }

  fmi2Status deserialize(bool legal) {
    if (buffers_.empty() || coin(0.05)) {
      fmi2FMUstate state = nullptr;
      const fmi2Status got = f_.DeSerializeFMUstate(c_, nullptr, 16, &state);
      if (legal) expect(Fn::DeSerializeFMUstate, got, {fmi2Error}, "NULL bytes"), after(got);
      return got;
    }
    const Buffer& b = pick_of(buffers_);
    std::vector<fmi2Byte> bytes = b.bytes;
    const int roll = pick(10);
    bool must_refuse = false;
    if (roll == 0) {
      bytes.resize(bytes.size() / 2), must_refuse = true;  // truncated
    } else if (roll == 1) {
      bytes.pop_back(), must_refuse = true;
    } else if (roll == 2) {
      bytes[static_cast<std::size_t>(pick(8))] ^= 0x20, must_refuse = true;  // not our magic
    } else if (roll == 3) {
      bytes.resize(std::min<std::size_t>(bytes.size(), 3)), must_refuse = true;
    }
    fmi2FMUstate state = nullptr;
    const bool into_held = roll >= 7 && !states_.empty();
    if (into_held) state = pick_of(states_).handle;  // overwrite a state we hold
    const bool null_out = roll == 4;
    const fmi2Status got = f_.DeSerializeFMUstate(c_, bytes.data(), bytes.size(), null_out ? nullptr : &state);
    if (legal) {
      expect(Fn::DeSerializeFMUstate, got, {(must_refuse || null_out) ? fmi2Error : fmi2OK}, "buffer");
      if (got == fmi2OK && state != nullptr) note_new_handle(state, b.snapshot);
      after(got);
    }
    return got;
  }

  // ---- Stepping and status
  fmi2Status do_step(bool legal) {
    const double hs[] = {1e-3, 5e-4, 2e-3, 1e-3, 1e-3, 1e-3, 5e-4, 2e-3, 1e-3, 1e-3, 1e-3, 1e-3,
                         0.0, -1e-3, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()};
    const double h = hs[pick(16)];
    const double now = model_.time.value_or(0.0);
    const int roll = pick(20);
    const double t = roll == 0 ? now + 0.25 : roll == 1 ? std::numeric_limits<double>::quiet_NaN() : now;
    const fmi2Status got = f_.DoStep(c_, t, h, coin(0.5) ? fmi2True : fmi2False);
    if (legal) {
      if (!model_.time) {
        expect(Fn::DoStep, got, {fmi2OK, fmi2Discard, fmi2Error}, "time unknown");
      } else if (!std::isfinite(h) || h <= 0.0 || roll <= 1) {
        expect(Fn::DoStep, got, {fmi2Error}, "bad step size or communication point");
      } else if (model_.stop && t + h > *model_.stop + 1e-6) {
        expect(Fn::DoStep, got, {fmi2Error}, "past stopTime");
      } else if (model_.stop && t + h > *model_.stop - 1e-6) {
        expect(Fn::DoStep, got, {fmi2OK, fmi2Discard, fmi2Error}, "at stopTime, rounding decides");
      } else {
        // Random inputs (NaN, 1e300) may make the integrator fail: a discard or an error.
        expect(Fn::DoStep, got, {fmi2OK, fmi2Discard, fmi2Error}, "valid step, random inputs");
      }
      if (got == fmi2OK) {
        model_.time = t + h;
      } else if (got == fmi2Discard) {
        model_.state = State::step_failed;
        model_.time = std::nullopt;
      }
      after(got);
    }
    return got;
  }

  fmi2Status get_status(Fn fn, bool legal) {
    // Only the four declared kinds: any other value is not representable in the C++ enum (and
    // UBSan stops the test process, not the FMU, at it).
    const fmi2StatusKind kinds[] = {fmi2DoStepStatus, fmi2PendingStatus, fmi2LastSuccessfulTime, fmi2Terminated};
    const fmi2StatusKind kind = kinds[pick(4)];
    const bool null_value = coin(0.1);
    fmi2Status st = fmi2OK;
    fmi2Real r = -1;
    fmi2Integer n = 0;
    fmi2Boolean b = 0;
    fmi2String s = nullptr;
    fmi2Status got = fmi2Error;
    switch (fn) {
      case Fn::GetStatus: got = f_.GetStatus(c_, kind, null_value ? nullptr : &st); break;
      case Fn::GetRealStatus: got = f_.GetRealStatus(c_, kind, null_value ? nullptr : &r); break;
      case Fn::GetIntegerStatus: got = f_.GetIntegerStatus(c_, kind, null_value ? nullptr : &n); break;
      case Fn::GetBooleanStatus: got = f_.GetBooleanStatus(c_, kind, null_value ? nullptr : &b); break;
      default: got = f_.GetStringStatus(c_, kind, null_value ? nullptr : &s); break;
    }
    if (legal) {
      // A status kind a function does not provide is fmi2Discard (§4.2.3).
      if (null_value) expect(fn, got, {fmi2Error}, "NULL value");
      else expect(fn, got, {fmi2OK, fmi2Discard}, "status kind");
      if (fn == Fn::GetRealStatus && kind == fmi2LastSuccessfulTime && got == fmi2OK && model_.time &&
          model_.state == State::step_complete) {
        EXPECT_NEAR(r, *model_.time, 1e-12 * std::max(1.0, std::abs(*model_.time)));
      }
      after(got);
    }
    return got;
  }

  const LoadedFmu& fmu_;
  const test::Fmi2Library& f_;
  const std::vector<Var>& vars_;
  std::mt19937_64 rng_;
  Tally& tally_;
  LogCounter log_;
  bool with_logger_;
  const fmi2CallbackFunctions callbacks_;
  fmi2Component c_ = nullptr;
  Snapshot model_;
  std::vector<HeldState> states_;
  std::vector<fmi2FMUstate> freed_;
  std::vector<Buffer> buffers_;
  int call_index_ = 0;
  int errors_before_ = 0;
  bool errors_logged_ = true;  // logStatusError is on unless the sequence switched it off
};

struct UnitFmu {
  const char* name;
  const char* path;
};

class RandomFmiCalls : public ::testing::TestWithParam<UnitFmu> {};

TEST_P(RandomFmiCalls, NeverCrashAndRefuseWhatTheStandardForbids) {
  const LoadedFmu fmu(GetParam().path);
  // The expectations above rely on these capabilities.
  EXPECT_EQ(fmu.md().cosimulation.at("canGetAndSetFMUstate"), "true");
  EXPECT_EQ(fmu.md().cosimulation.at("canSerializeFMUstate"), "true");
  const auto attr = [&](const char* key) {
    const auto it = fmu.md().cosimulation.find(key);
    return it == fmu.md().cosimulation.end() ? std::string("false") : it->second;
  };
  ASSERT_NE(attr("providesDirectionalDerivative"), "true");
  ASSERT_NE(attr("canInterpolateInputs"), "true");
  ASSERT_TRUE(attr("maxOutputDerivativeOrder") == "0" || attr("maxOutputDerivativeOrder") == "false");

  std::vector<Var> vars;
  for (const auto& v : fmu.md().variables) {
    vars.push_back({v.vr, v.type, v.causality, v.variability, effective_initial(v)});
  }
  Tally tally;
  for (int seed = 0; seed < kSeeds && !HasFailure(); ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    RandomSession(fmu, vars, static_cast<std::uint64_t>(seed) * 7919U + 17U, tally).run();
  }
  // Every entry point was exercised, and most calls were legal enough to get past the guard.
  EXPECT_EQ(tally.per_function.size(), static_cast<std::size_t>(Fn::count));
  EXPECT_EQ(tally.calls, static_cast<long>(kSeeds) * kCallsPerSeed);
  // The sequences reach stepping: some steps succeed.
  EXPECT_GT(tally.steps_ok, 0);
  std::printf("[ random calls ] %s: %d seeds, %ld calls: %ld illegal in their state, %ld refused with fmi2Error "
              "in all, %ld with a NULL instance, %ld good steps, %ld discarded steps; %ld refused instantiations\n",
              GetParam().name, kSeeds, tally.calls, tally.illegal, tally.refused, tally.null_component,
              tally.steps_ok, tally.discards, tally.instantiate_refused);
  RecordProperty("calls", static_cast<int>(tally.calls));
}

INSTANTIATE_TEST_SUITE_P(Units, RandomFmiCalls,
                         ::testing::Values(UnitFmu{"DualArmPlant", DUALCAP_PLANT_FMU},
                                           UnitFmu{"ImpactContact", DUALCAP_CONTACT_FMU},
                                           UnitFmu{"CaptureController", DUALCAP_CONTROLLER_FMU}),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace dualcap::robustness
