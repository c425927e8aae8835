// The FMU engine: the three FMUs (DualArmPlant, ImpactContact, CaptureController) through the
// master's system (master/system: SSP system, Gauss-Seidel stepping), the path an external user
// takes. Each engine loads its own copy of the system (its own unpacked FMUs); each run makes
// fresh instances with every parameter of the RunSpec as a start value.
//
// Signals at t_n pair the plant's outputs at t_n with what the contact and the controller
// computed from them, which under sample and hold they deliver after their step from t_n: the
// same points the in-process engine sees, so the outcome rules judge both alike.
#pragma once

#include <filesystem>
#include <memory>

#include "dualcap/sweep/run_engine.hpp"

namespace dualcap::sweep {

// The capture system of this build (build/capture/SystemStructure.ssd with its three FMUs).
[[nodiscard]] std::filesystem::path default_capture_system();

class FmuEngine final : public RunEngine {
 public:
  // Loads the system (.ssp or .ssd) with components plant, contact and controller; throws the
  // master's LoadError when it cannot.
  explicit FmuEngine(const std::filesystem::path& system_file);
  ~FmuEngine() override;
  FmuEngine(const FmuEngine&) = delete;
  FmuEngine& operator=(const FmuEngine&) = delete;

  [[nodiscard]] std::string_view name() const noexcept override { return "fmu"; }
  // Besides RunSpec::validate(), refuses (std::invalid_argument) what the FMUs do not offer:
  // target.dx/dy, contact_step (the system refines on the previous step's flags, not the
  // direct path's), the continuous contact coupling.
  scenario::RunSummary run(const RunSpec& spec, RunObserver* observer = nullptr) override;

 private:
  struct Loaded;
  std::unique_ptr<Loaded> loaded_;
};

}  // namespace dualcap::sweep
