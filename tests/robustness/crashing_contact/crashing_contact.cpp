#include "crashing_contact.hpp"

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <thread>

namespace dualcap::test {
namespace {

// A store through an address the compiler cannot know is null (so it is not turned into a
// trap instruction); not instrumented by UBSan, so that a sanitizer build crashes the same way.
__attribute__((noinline, no_sanitize("undefined"))) void write_through_null() {
  volatile std::uintptr_t address = 0;
  *reinterpret_cast<volatile int*>(address) = 1;
}

}  // namespace

CrashingContact::CrashingContact()
    : Model({.model_name = "CrashingContact",
             .model_identifier = "CrashingContact",
             .description = "Test only: ImpactContact that crashes in fmi2DoStep for contact.friction = "
                            "0.666 (SIGSEGV), 0.667 (SIGABRT), 0.668 (hangs) or 0.669 (exit(0))",
             .default_experiment = {.start_time = 0.0, .stop_time = 30.0, .tolerance = 1e-8, .step_size = 1e-3}}) {
  using fmu::Causality;
  using fmu::Type;
  for (const fmu::Variable& v : inner_.variables()) {
    const auto declared = [&]() -> fmu::VariableBuilder {
      if (v.causality == Causality::parameter) {
        switch (v.type) {
          case Type::real: return parameter(v.name, *v.real, v.start_real, v.unit, v.description);
          case Type::integer: return parameter(v.name, *v.integer, v.start_integer, v.description);
          case Type::boolean: return parameter(v.name, *v.boolean, v.start_boolean, v.description);
          case Type::string: return parameter(v.name, *v.string, v.start_string, v.description);
        }
      }
      if (v.causality == Causality::input) {
        switch (v.type) {
          case Type::real: return input(v.name, *v.real, v.start_real, v.unit, v.description);
          case Type::integer: return input(v.name, *v.integer, v.start_integer, v.description);
          case Type::boolean: return input(v.name, *v.boolean, v.start_boolean, v.description);
          case Type::string: break;
        }
      }
      if (v.causality == Causality::output) {
        switch (v.type) {
          case Type::real: return output(v.name, *v.real, v.unit, v.description);
          case Type::integer: return output(v.name, *v.integer, v.description);
          case Type::boolean: return output(v.name, *v.boolean, v.description);
          case Type::string: break;
        }
      }
      throw std::logic_error("CrashingContact cannot mirror " + v.name);
    }();
    fmu::VariableBuilder builder = declared;
    builder.check(v.check).variability(v.variability).library_field(v.library_field).depends_on(v.dependencies);
    if (v.min) builder.min(*v.min);
    if (v.max) builder.max(*v.max);
    if (v.name == "contact.friction") friction_ = v.real;
  }
  if (friction_ == nullptr) throw std::logic_error("ImpactContact has no contact.friction");
}

fmu::StepOutcome CrashingContact::do_step(double time, double step) {
  // A log line first, as a failing FMU might print: the sweep forwards it with the run id.
  if (*friction_ == CrashFriction::segfault) {
    std::fputs("CrashingContact: writing through a null pointer\n", stderr);
    write_through_null();
  }
  if (*friction_ == CrashFriction::abort) {
    std::fputs("CrashingContact: calling abort()\n", stderr);
    std::abort();
  }
  if (*friction_ == CrashFriction::exit) {
    std::fputs("CrashingContact: calling exit(0)\n", stderr);
    std::exit(0);
  }
  while (*friction_ == CrashFriction::hang) std::this_thread::sleep_for(std::chrono::seconds(1));
  return inner_.do_step(time, step);
}

}  // namespace dualcap::test
