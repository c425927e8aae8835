#include "dualcap/sweep/fmu_engine.hpp"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "dualcap/master/ssp/system_package.hpp"
#include "dualcap/master/system/system.hpp"
#include "dualcap/master/system/system_simulation.hpp"
#include "dualcap/plant/robot_model.hpp"
#include "dualcap/sweep/parameter_table.hpp"

namespace dualcap::sweep {
namespace {

namespace ix = plant::index;
// Every parameter of the three units from the spec, typed, straight from the parameter table
// (the .ssd's bindings are overridden): each system row's value goes to its variable and its
// mirrors; run-level rows are the master's, aliases are carried by their system rows.
std::vector<master::SystemStartValue> start_values(const master::System& system, const RunSpec& spec) {
  std::vector<master::SystemStartValue> out;
  for (const Parameter& p : parameter_table().parameters()) {
    if (p.scope != Scope::system) continue;
    const double value = p.get(spec);
    for (const std::string& name : p.writes) {
      const auto port = system.find(name);
      if (!port) throw std::runtime_error("the capture system has no parameter " + name);
      switch (system.type_of(*port)) {
        case master::model::VariableType::Real: out.push_back({*port, value}); break;
        case master::model::VariableType::Integer:
        case master::model::VariableType::Enumeration: out.push_back({*port, static_cast<std::int32_t>(value)}); break;
        case master::model::VariableType::Boolean: out.push_back({*port, value != 0.0}); break;
        case master::model::VariableType::String: throw std::runtime_error(name + " is a String: not a parameter of the table");
      }
    }
  }
  return out;
}

// The recorded signals, in the order of Recorded's fields below.
constexpr std::array<const char*, 12> kPlantPositions{
    "plant.base.x", "plant.base.y", "plant.base.theta", "plant.arm1.q[1]", "plant.arm1.q[2]", "plant.arm1.q[3]",
    "plant.arm2.q[1]", "plant.arm2.q[2]", "plant.arm2.q[3]", "plant.target.x", "plant.target.y", "plant.target.theta"};
constexpr std::array<const char*, 12> kPlantRates{
    "plant.base.vx", "plant.base.vy", "plant.base.omega", "plant.arm1.qd[1]", "plant.arm1.qd[2]", "plant.arm1.qd[3]",
    "plant.arm2.qd[1]", "plant.arm2.qd[2]", "plant.arm2.qd[3]", "plant.target.vx", "plant.target.vy", "plant.target.omega"};
constexpr std::array<const char*, 11> kUnitOutputs{
    "contact.contact1", "contact.contact2", "contact.normal_force1", "contact.normal_force2",
    "contact.base_distance", "controller.phase", "controller.impacts1", "controller.impacts2",
    "controller.tracking_arm", "controller.confluence.x", "controller.confluence.y"};
enum UnitOutput {
  contact1, contact2, force1, force2, base_distance, phase, impacts1, impacts2, tracking_arm, confluence_x, confluence_y
};

std::vector<std::string> recorded_names() {
  std::vector<std::string> names(kPlantPositions.begin(), kPlantPositions.end());
  names.insert(names.end(), kPlantRates.begin(), kPlantRates.end());
  names.insert(names.end(), kUnitOutputs.begin(), kUnitOutputs.end());
  return names;
}

// Channel index of each recorded name, resolved once per run (no look-up while stepping).
std::vector<std::size_t> channel_indices(std::span<const master::Channel> channels, const std::vector<std::string>& names) {
  std::vector<std::size_t> indices;
  for (const std::string& name : names) {
    std::size_t i = 0;
    while (i < channels.size() && channels[i].name != name) ++i;
    if (i == channels.size()) throw std::runtime_error("the capture system records no " + name);
    indices.push_back(i);
  }
  return indices;
}

}  // namespace

std::filesystem::path default_capture_system() { return DUALCAP_CAPTURE_SYSTEM; }

struct FmuEngine::Loaded {
  master::ssp::SystemPackage package;  // keeps an unpacked .ssp alive while the system runs
  master::System system;
};

FmuEngine::FmuEngine(const std::filesystem::path& system_file) {
  auto package = master::ssp::SystemPackage::open(system_file);
  auto system = master::System::load(package.structure());
  loaded_ = std::make_unique<Loaded>(Loaded{std::move(package), std::move(system)});
}

FmuEngine::~FmuEngine() = default;

scenario::RunSummary FmuEngine::run(const RunSpec& spec, RunObserver* observer) {
  spec.validate();
  const direct::Scenario& s = spec.scenario;
  if (s.contact_step != 0.0) {
    throw std::invalid_argument("contact_step: not offered by the FMU engine (use --engine direct)");
  }
  if (spec.options.coupling != direct::ContactCoupling::sampled) {
    throw std::invalid_argument("the FMU engine couples by sample and hold only");
  }
  const master::System& system = loaded_->system;
  master::SystemSetup setup;
  setup.start_values = start_values(system, spec);
  const std::vector<std::string> names = recorded_names();
  setup.recorded = names;
  master::SystemSimulation simulation(system, std::move(setup));
  const std::vector<std::size_t> index = channel_indices(simulation.channels(), names);

  const double h = s.communication_step;
  const double end_time = spec.options.rules.end_time;
  // One step beyond the end: the contact and the controller report on t_n after stepping from it.
  simulation.initialize(0.0, end_time + 2.0 * h);

  const plant::RobotModel model(s.plant);
  plant::RobotKinematics kin;
  TrajectoryRow row;
  scenario::RunSignals signals;
  scenario::RunSummarizer summarizer(spec.options.rules, scenario::OutcomeModel::of(s.plant, s.control.grasp));
  plant::PlantState state;  // the plant at t_n
  const auto read_plant = [&](const master::Sample& sample) {
    for (int i = 0; i < plant::kPlantDof; ++i) {
      state.q[i] = sample.number(index[i]);
      state.qdot[i] = sample.number(index[plant::kPlantDof + i]);
    }
  };
  read_plant(simulation.sample());
  const double last_time = end_time - 0.5 * h;  // the last point lands on the end time
  for (std::int64_t n = 0;; ++n) {
    const double t = static_cast<double>(n) * h;  // integer ticks: no drift
    simulation.step(t, h);
    const master::Sample sample = simulation.sample();
    const auto unit = [&](UnitOutput o) { return sample.number(index[2 * plant::kPlantDof + o]); };
    signals.outcome.time = t;
    signals.outcome.in_contact = {unit(contact1) != 0.0, unit(contact2) != 0.0};
    signals.outcome.base_distance = unit(base_distance);
    scenario::fill_plant_signals(state, signals);
    signals.normal_force = {unit(force1), unit(force2)};
    signals.impacts = {static_cast<int>(unit(impacts1)), static_cast<int>(unit(impacts2))};
    signals.outcome.tracking_arm = static_cast<int>(unit(tracking_arm)) - 1;  // 0 none, 1, 2 -> -1, 0, 1
    signals.outcome.confluence_point = {unit(confluence_x), unit(confluence_y)};
    if (observer != nullptr) {
      model.evaluate(state.robot_q(), state.robot_qdot(), kin);
      row.time = t;
      row.state = state;
      row.joints = kin.joints;
      row.base_corners = kin.base_corners;
      row.in_contact = signals.outcome.in_contact;
      row.normal_force = signals.normal_force;
      row.base_distance = signals.outcome.base_distance;
      row.phase = static_cast<controller::Phase>(static_cast<int>(unit(phase)));
      row.impacts = signals.impacts;
      observer->on_point(signals, row);
    }
    const bool decided = summarizer.update(signals);
    if ((decided && spec.options.stop_when_decided) || t >= last_time) break;
    read_plant(sample);  // the plant at t_{n+1}
  }
  simulation.terminate();
  return summarizer.finish();
}

}  // namespace dualcap::sweep
