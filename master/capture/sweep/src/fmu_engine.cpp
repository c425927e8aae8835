#include "dualcap/sweep/fmu_engine.hpp"

#include <stdexcept>
#include <string>
#include <vector>

#include "dualcap/direct/capture_channels.hpp"
#include "dualcap/direct/setup.hpp"
#include "dualcap/master/ssp/system_package.hpp"
#include "dualcap/master/system/system.hpp"
#include "dualcap/master/system/system_simulation.hpp"
#include "dualcap/scenario/capture_run.hpp"

namespace dualcap::sweep {
namespace {

// Every parameter of the three units as a start value of its variable, typed (the .ssd's
// bindings are overridden).
std::vector<master::SystemStartValue> start_values(const master::System& system, const RunSpec& spec) {
  std::vector<master::SystemStartValue> out;
  for (const direct::Setting& setting : spec.settings) {
    const std::string name(setting.name);
    const auto port = system.find(name);
    if (!port) throw std::runtime_error("the capture system has no parameter " + name);
    switch (system.type_of(*port)) {
      case master::model::VariableType::Real: out.push_back({*port, setting.value}); break;
      case master::model::VariableType::Integer:
      case master::model::VariableType::Enumeration: out.push_back({*port, static_cast<std::int32_t>(setting.value)}); break;
      case master::model::VariableType::Boolean: out.push_back({*port, setting.value != 0.0}); break;
      case master::model::VariableType::String: throw std::runtime_error(name + " is a String: not a unit parameter");
    }
  }
  return out;
}

// The capture channels, recorded under the system's names.
std::vector<std::string> recorded_names() {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < direct::kCaptureChannelCount; ++i) names.emplace_back(direct::capture_channel(i).name);
  return names;
}

}  // namespace

std::filesystem::path default_capture_system() { return DUALCAP_CAPTURE_SYSTEM; }

struct FmuEngine::Loaded {
  master::ssp::SystemPackage package;  // keeps an unpacked .ssp alive while the system runs
  master::System system;
};

FmuEngine::FmuEngine(const std::filesystem::path& system_file, bool strict) {
  auto package = master::ssp::SystemPackage::open(system_file);
  master::LoadOptions options;
  options.strict = strict;
  auto system = master::System::load(package.structure(), options);
  loaded_ = std::make_unique<Loaded>(Loaded{std::move(package), std::move(system)});
}

FmuEngine::~FmuEngine() = default;

scenario::RunSummary FmuEngine::run(const RunSpec& spec, RunObserver* observer) {
  // The settings checked as RunSpec::validate() does; the outcome rules and the drawing of the
  // robot read the robot's geometry and the grasp rule off the same structs.
  const direct::Setup s = direct::Setup::validated(spec.settings, spec.communication_step, spec.contact_step);
  spec.options.rules.validate();
  if (spec.options.coupling != direct::ContactCoupling::sampled) {
    throw std::invalid_argument("the FMU engine couples by sample and hold only");
  }
  const master::System& system = loaded_->system;
  master::SystemSetup setup;
  setup.start_values = start_values(system, spec);
  setup.recorded = recorded_names();
  if (s.contact_step > 0.0) {
    // The in-process engine's refinement, on the same flags (the contact's, last reported).
    setup.refinement = master::StepRefinement{{"contact.contact1", "contact.contact2"}, s.contact_step};
  }
  master::SystemSimulation simulation(system, std::move(setup));
  return scenario::run_capture(simulation, spec.options, scenario::OutcomeModel::of(s.plant, s.control.grasp),
                               s.communication_step, scenario::trajectory_points(s.plant, observer));
}

}  // namespace dualcap::sweep
