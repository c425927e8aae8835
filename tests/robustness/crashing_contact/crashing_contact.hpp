// CrashingContact (test only, never shipped): ImpactContact with every variable under the same
// name, so that it stands in for the `contact` component of the capture system, except that its
// fmi2DoStep really crashes, ends the process or hangs for four values of contact.friction. The
// stand-in for a third-party FMU that segfaults, aborts, calls exit(0) or hangs, for the tests of
// `dualcap sweep --isolate` and of the report of a dying FMU.
#pragma once

#include "impact_contact.hpp"

namespace dualcap::test {

struct CrashFriction {
  static constexpr double segfault = 0.666;  // writes through a null pointer: SIGSEGV
  static constexpr double abort = 0.667;     // std::abort(): SIGABRT
  static constexpr double hang = 0.668;      // never returns (for --child-timeout)
  static constexpr double exit = 0.669;      // std::exit(0): the process ends "successfully"
};

class CrashingContact final : public fmu::Model {
 public:
  CrashingContact();

  void setup_experiment(const fmu::Experiment& e) override { inner_.setup_experiment(e); }
  void enter_initialization() override { inner_.enter_initialization(); }
  void update_initial_outputs() override { inner_.update_initial_outputs(); }
  void exit_initialization() override { inner_.exit_initialization(); }
  fmu::StepOutcome do_step(double time, double step) override;
  void terminate() override { inner_.terminate(); }
  void reset() override { inner_.reset(); }

 private:
  fmus::ImpactContact inner_;        // the real unit; our variables are its variables
  const double* friction_ = nullptr;  // inner_'s contact.friction
};

}  // namespace dualcap::test
