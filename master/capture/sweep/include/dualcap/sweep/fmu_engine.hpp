// The FMU engine: the three FMUs (DualArmPlant, ImpactContact, CaptureController) through the
// master's system (master/importer/src/system: SSP system, Gauss-Seidel stepping), the path an external user
// takes. Each engine loads its own copy of the system (its own unpacked FMUs); each run makes
// fresh instances with every parameter of the RunSpec as a start value.
//
// The run is scenario::run_capture over the system (master::run with the capture monitor): the
// same points and the same outcome rules as the in-process engine.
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
  // `strict`: the system's undriven inputs are refused (master::LoadOptions::strict).
  explicit FmuEngine(const std::filesystem::path& system_file, bool strict = false);
  ~FmuEngine() override;
  FmuEngine(const FmuEngine&) = delete;
  FmuEngine& operator=(const FmuEngine&) = delete;

  [[nodiscard]] std::string_view name() const noexcept override { return "fmu"; }
  // Besides RunSpec::validate(), refuses (std::invalid_argument) the continuous contact coupling,
  // which the FMUs do not offer; a contact_step refines the system's steps (StepRefinement).
  scenario::RunSummary run(const RunSpec& spec, RunObserver* observer = nullptr) override;

 private:
  struct Loaded;
  std::unique_ptr<Loaded> loaded_;
};

}  // namespace dualcap::sweep
