#include "dualcap/master/system/system_simulation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <variant>

#include "dualcap/master/algorithm/sub_steps.hpp"
#include "dualcap/master/input/setting_error.hpp"
#include "dualcap/master/model/value_text.hpp"

namespace dualcap::master {

using model::VariableType;

std::string_view to_string(CouplingAlgorithm algorithm) noexcept {
  return algorithm == CouplingAlgorithm::Jacobi ? "jacobi" : "gauss-seidel";
}

std::optional<CouplingAlgorithm> parse_coupling_algorithm(std::string_view text) noexcept {
  if (text == "gauss-seidel") return CouplingAlgorithm::GaussSeidel;
  if (text == "jacobi") return CouplingAlgorithm::Jacobi;
  return std::nullopt;
}

namespace {

constexpr std::size_t kStringCapacity = 64;  // strings longer than this allocate when they grow

fmi2::fmi2ValueReference value_reference(const System& system, const Port& port) {
  return system.components()[port.component].model().variables[port.index].value_reference;
}

// The ports to record: the names asked for, else the system's output connectors, else every
// output of every component (in component order, then model order).
std::vector<Port> recorded_ports(const System& system, const std::vector<std::string>& names) {
  std::vector<Port> recorded;
  for (const auto& name : names) {
    const auto port = system.find(name);
    if (!port) {
      throw SettingError(Setting::recorded, "",
                         "no variable " + model::in_quotes(name) +
                             " in the system (names are component.variable, or a system connector)");
    }
    recorded.push_back(*port);
  }
  if (!names.empty()) return recorded;
  for (std::size_t i = 0; i < system.connectors().size(); ++i) {
    if (system.connectors()[i].kind == ssp::ConnectorKind::Output) recorded.push_back({Port::kSystem, i});
  }
  if (!recorded.empty()) return recorded;
  const auto components = system.components();
  for (std::size_t c = 0; c < components.size(); ++c) {
    for (const auto& output : components[c].model().model_structure.outputs) recorded.push_back({c, output.variable});
  }
  return recorded;
}

// The Boolean signals of a refinement, checked: each exists and is Boolean, and every unit can
// take the finer step.
std::vector<Port> refinement_ports(const System& system, const StepRefinement& refinement) {
  if (!(std::isfinite(refinement.step) && refinement.step > 0.0)) {
    throw SettingError(Setting::refinement_step, "", "must be finite and > 0 (got " + model::to_text(refinement.step) + ")");
  }
  if (refinement.while_true.empty()) throw SettingError(Setting::refinement_step, "", "no signal to refine while");
  std::vector<Port> refine;
  for (const auto& name : refinement.while_true) {
    const auto port = system.find(name);
    if (!port) throw SettingError(Setting::refinement_signal, "", "no variable " + model::in_quotes(name) + " in the system");
    if (system.type_of(*port) != VariableType::Boolean) {
      throw SettingError(Setting::refinement_signal, name,
                         "the signal is " + std::string(model::to_string(system.type_of(*port))) + ", not Boolean");
    }
    refine.push_back(*port);
  }
  for (const auto& c : system.components()) {
    if (!c.fmu->co_simulation().can_handle_variable_communication_step_size) {
      throw SettingError(Setting::refinement_step, "",
                         "component " + model::in_quotes(c.name) +
                             " cannot change its communication step (canHandleVariableCommunicationStepSize is false)");
    }
  }
  return refine;
}

}  // namespace

SystemSimulation::SystemSimulation(const System& system, SystemSetup setup)
    : system_(&system), algorithm_(setup.algorithm), order_(system.order().gauss_seidel), tolerance_(setup.tolerance) {
  instantiate_units(setup.instance_options);
  override_start_values(std::move(setup.start_values));
  const std::vector<Port> recorded = recorded_ports(system, setup.recorded);
  std::vector<Port> refine;
  if (setup.refinement) {
    refine = refinement_ports(system, *setup.refinement);
    refine_step_ = setup.refinement->step;
  }
  allocate_signal_table(recorded, refine);
  resolve_coupled_inputs();
  resolve_channels(recorded);
  for (const auto& port : refine) refine_slots_.push_back(find_slot(source_of(port)).index);
}

void SystemSimulation::instantiate_units(const InstanceOptions& options) {
  const auto components = system_->components();
  units_.reserve(components.size());
  for (const auto& c : components) {
    units_.push_back(Unit{Instance(c.fmu, c.name, options), c.start_values, {}, {}, {}, {}, {}, {}, {}, {}, {}});
  }
}

// --set over the bindings; a system connector keeps its value in system_values_.
void SystemSimulation::override_start_values(std::vector<SystemStartValue> start_values) {
  for (std::size_t i = 0; i < system_->connectors().size(); ++i) {
    system_values_.emplace_back(Port{Port::kSystem, i}, system_->connectors()[i].value);
  }
  for (auto& start : start_values) {
    if (start.port.is_system()) {
      system_values_[start.port.index].second = std::move(start.value);
      continue;
    }
    auto& list = units_[start.port.component].start_values;
    const auto it = std::find_if(list.begin(), list.end(), [&](const StartValue& s) { return s.variable == start.port.index; });
    if (it != list.end()) {
      it->value = std::move(start.value);
    } else {
      list.push_back({start.port.index, std::move(start.value)});
    }
  }
}

Port SystemSimulation::source_of(const Port& port) const {
  // A system output shows the component output that drives it.
  if (port.is_system() && system_->connectors()[port.index].kind == ssp::ConnectorKind::Output) {
    if (const auto k = system_->driver_of(port)) return system_->couplings()[*k].from;
  }
  return port;
}

// The outputs each unit is read for after it steps: coupled, recorded and refinement signals,
// each once, in ascending value references (the order in which an FMU serves a block fastest).
std::vector<std::vector<std::size_t>> SystemSimulation::reads_per_unit(std::span<const Port> recorded,
                                                                       std::span<const Port> refine) const {
  std::vector<std::vector<std::size_t>> reads(units_.size());
  auto want = [&](const Port& p) {
    if (p.is_system()) return;
    auto& list = reads[p.component];
    if (std::find(list.begin(), list.end(), p.index) == list.end()) list.push_back(p.index);
  };
  for (const auto& k : system_->couplings()) want(k.from);
  for (const auto& p : recorded) want(source_of(p));
  for (const auto& p : refine) want(source_of(p));
  for (std::size_t c = 0; c < reads.size(); ++c) {
    std::sort(reads[c].begin(), reads[c].end(), [&](std::size_t a, std::size_t b) {
      return value_reference(*system_, {c, a}) < value_reference(*system_, {c, b});
    });
  }
  return reads;
}

// Unit `c`'s reads in consecutive slots per type, so that one fmi2Get call per type fills them.
void SystemSimulation::allocate_unit_reads(std::size_t c, std::span<const std::size_t> reads) {
  const auto& model = system_->components()[c].model();
  auto& unit = units_[c];
  auto allocate = [&](Read& read, Table table, auto accepts, auto& storage) {
    read.first = storage.size();
    for (const std::size_t v : reads) {
      if (!accepts(model.variables[v].type)) continue;
      read.vr.push_back(model.variables[v].value_reference);
      slots_.push_back({Port{c, v}, Slot{table, storage.size()}});
      storage.emplace_back();
    }
  };
  allocate(unit.reals, Table::Real, [](VariableType t) { return t == VariableType::Real; }, reals_);
  allocate(unit.integers, Table::Integer,
           [](VariableType t) { return t == VariableType::Integer || t == VariableType::Enumeration; }, integers_);
  allocate(unit.booleans, Table::Boolean, [](VariableType t) { return t == VariableType::Boolean; }, booleans_);
  allocate(unit.strings, Table::String, [](VariableType t) { return t == VariableType::String; }, strings_);
  unit.string_buffer.resize(unit.strings.vr.size(), nullptr);
}

void SystemSimulation::allocate_signal_table(std::span<const Port> recorded, std::span<const Port> refine) {
  const auto reads = reads_per_unit(recorded, refine);
  for (std::size_t c = 0; c < units_.size(); ++c) allocate_unit_reads(c, reads[c]);
  for (auto& text : strings_) text.reserve(kStringCapacity);
  // System connectors that are sources (or undriven outputs) hold their own value.
  for (std::size_t i = 0; i < system_->connectors().size(); ++i) {
    const Port port{Port::kSystem, i};
    if (source_of(port) == port) (void)slot_of(port);
  }
}

// Every coupled input of a component, as a position in its unit's fmi2Set block of that type;
// each block in ascending value references, as the reads.
void SystemSimulation::resolve_coupled_inputs() {
  std::vector<Coupling> into_components;
  for (const auto& k : system_->couplings()) {
    if (!k.to.is_system()) into_components.push_back(k);
  }
  std::sort(into_components.begin(), into_components.end(), [&](const Coupling& a, const Coupling& b) {
    return value_reference(*system_, a.to) < value_reference(*system_, b.to);
  });
  for (const auto& k : into_components) {
    auto& unit = units_[k.to.component];
    const auto& variable = system_->components()[k.to.component].model().variables[k.to.index];
    const Slot from = find_slot(k.from);
    auto add = [&](auto& write) {
      write.vr.push_back(variable.value_reference);
      write.source.push_back(from.index);
      write.buffer.emplace_back();
    };
    switch (from.table) {
      case Table::Real: add(unit.real_inputs); break;
      case Table::Integer: add(unit.integer_inputs); break;
      case Table::Boolean: add(unit.boolean_inputs); break;
      case Table::String: add(unit.string_inputs); break;
    }
  }
}

// One channel per recorded port, copied from its source's slot by sample().
void SystemSimulation::resolve_channels(std::span<const Port> recorded) {
  std::size_t next_number = 0, next_string = 0;
  for (const auto& port : recorded) {
    const auto type = system_->type_of(port);
    Channel channel{system_->name_of(port), type, system_->unit_of(port), 0};
    channel.slot = type == VariableType::String ? next_string++ : next_number++;
    if (port.component != Port::kSystem) {
      channel.description = system_->components()[port.component].model().variables[port.index].description;
    }
    const Slot from = find_slot(source_of(port));
    auto& copies = sample_copies_[static_cast<std::size_t>(from.table)];
    if (!copies.empty() && copies.back().from + copies.back().count == from.index &&
        copies.back().to + copies.back().count == channel.slot) {
      ++copies.back().count;
    } else {
      copies.push_back({from.index, channel.slot});
    }
    channels_.push_back(std::move(channel));
  }
  numbers_.resize(next_number);
  texts_.resize(next_string);
}

SystemSimulation::Slot SystemSimulation::slot_of(const Port& port) {
  for (const auto& [p, slot] : slots_) {
    if (p == port) return slot;
  }
  const auto type = system_->type_of(port);
  Slot slot;
  switch (type) {
    case VariableType::Real: slot = {Table::Real, reals_.size()}; reals_.emplace_back(); break;
    case VariableType::Integer:
    case VariableType::Enumeration: slot = {Table::Integer, integers_.size()}; integers_.emplace_back(); break;
    case VariableType::Boolean: slot = {Table::Boolean, booleans_.size()}; booleans_.emplace_back(); break;
    case VariableType::String:
      slot = {Table::String, strings_.size()};
      strings_.emplace_back().reserve(kStringCapacity);
      break;
  }
  slots_.push_back({port, slot});
  return slot;
}

SystemSimulation::Slot SystemSimulation::find_slot(const Port& port) const {
  for (const auto& [p, slot] : slots_) {
    if (p == port) return slot;
  }
  throw std::logic_error("SystemSimulation: no slot for " + system_->name_of(port));
}

bool SystemSimulation::can_handle_variable_step() const {
  return std::all_of(units_.begin(), units_.end(), [](const Unit& u) {
    return u.instance.fmu().co_simulation().can_handle_variable_communication_step_size;
  });
}

void SystemSimulation::set_inputs(Unit& unit) {
  // The block of one fmi2Set call, gathered from its sources' slots (resolved at setup).
  auto gather = [](auto& write, const auto& table) {
    const std::size_t* const source = write.source.data();
    const auto* const from = table.data();
    auto* const into = write.buffer.data();
    const std::size_t n = write.buffer.size();
    for (std::size_t i = 0; i < n; ++i) into[i] = from[source[i]];
  };
  if (!unit.real_inputs.vr.empty()) {
    gather(unit.real_inputs, reals_);
    unit.instance.set_real(unit.real_inputs.vr, unit.real_inputs.buffer);
  }
  if (!unit.integer_inputs.vr.empty()) {
    gather(unit.integer_inputs, integers_);
    unit.instance.set_integer(unit.integer_inputs.vr, unit.integer_inputs.buffer);
  }
  if (!unit.boolean_inputs.vr.empty()) {
    gather(unit.boolean_inputs, booleans_);
    unit.instance.set_boolean(unit.boolean_inputs.vr, unit.boolean_inputs.buffer);
  }
  if (!unit.string_inputs.vr.empty()) {
    auto& w = unit.string_inputs;
    for (std::size_t i = 0; i < w.vr.size(); ++i) w.buffer[i] = strings_[w.source[i]].c_str();
    unit.instance.set_string(w.vr, w.buffer);
  }
}

void SystemSimulation::get_outputs(Unit& unit) {
  if (!unit.reals.vr.empty()) {
    unit.instance.get_real(unit.reals.vr, std::span(reals_).subspan(unit.reals.first, unit.reals.vr.size()));
  }
  if (!unit.integers.vr.empty()) {
    unit.instance.get_integer(unit.integers.vr, std::span(integers_).subspan(unit.integers.first, unit.integers.vr.size()));
  }
  if (!unit.booleans.vr.empty()) {
    unit.instance.get_boolean(unit.booleans.vr, std::span(booleans_).subspan(unit.booleans.first, unit.booleans.vr.size()));
  }
  // Strings last: the FMU's string buffers stay valid only until its next call.
  if (!unit.strings.vr.empty()) {
    unit.instance.get_string(unit.strings.vr, unit.string_buffer);
    for (std::size_t i = 0; i < unit.strings.vr.size(); ++i) {
      strings_[unit.strings.first + i].assign(unit.string_buffer[i] != nullptr ? unit.string_buffer[i] : "");
    }
  }
}

void SystemSimulation::set_one(std::size_t component, std::size_t variable, Slot from) {
  auto& instance = units_[component].instance;
  const Instance::ValueReference vr[] = {system_->components()[component].model().variables[variable].value_reference};
  switch (from.table) {
    case Table::Real: instance.set_real(vr, std::span(reals_).subspan(from.index, 1)); break;
    case Table::Integer: instance.set_integer(vr, std::span(integers_).subspan(from.index, 1)); break;
    case Table::Boolean: instance.set_boolean(vr, std::span(booleans_).subspan(from.index, 1)); break;
    case Table::String: {
      const fmi2::fmi2String value[] = {strings_[from.index].c_str()};
      instance.set_string(vr, value);
      break;
    }
  }
}

void SystemSimulation::get_one(std::size_t component, std::size_t variable, Slot into) {
  auto& instance = units_[component].instance;
  const Instance::ValueReference vr[] = {system_->components()[component].model().variables[variable].value_reference};
  switch (into.table) {
    case Table::Real: instance.get_real(vr, std::span(reals_).subspan(into.index, 1)); break;
    case Table::Integer: instance.get_integer(vr, std::span(integers_).subspan(into.index, 1)); break;
    case Table::Boolean: instance.get_boolean(vr, std::span(booleans_).subspan(into.index, 1)); break;
    case Table::String: {
      fmi2::fmi2String value[] = {nullptr};
      instance.get_string(vr, value);
      strings_[into.index].assign(value[0] != nullptr ? value[0] : "");
      break;
    }
  }
}

void SystemSimulation::initialize(double start, double stop) {
  for (auto& unit : units_) {
    unit.instance.setup_experiment(start, stop, tolerance_);
    apply_start_values(unit.instance, unit.start_values, StartPhase::Instantiated);
  }
  for (auto& unit : units_) unit.instance.enter_initialization_mode();
  for (auto& unit : units_) apply_start_values(unit.instance, unit.start_values, StartPhase::Initialization);
  // The system's own inputs and parameters: constants in the table.
  for (const auto& [port, value] : system_values_) {
    const auto kind = system_->connectors()[port.index].kind;
    if (kind == ssp::ConnectorKind::Output) continue;
    const Slot slot = find_slot(port);
    std::visit(
        [&](const auto& v) {
          using T = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<T, double>) reals_[slot.index] = v;
          else if constexpr (std::is_same_v<T, std::int32_t>) integers_[slot.index] = v;
          else if constexpr (std::is_same_v<T, bool>) booleans_[slot.index] = v ? fmi2::fmi2True : fmi2::fmi2False;
          else strings_[slot.index] = v;
        },
        value);
  }
  // Get-after-set is allowed in initialization mode: propagate in dependency order, so every
  // output is read after the inputs it depends on have their final values.
  const auto couplings = system_->couplings();
  for (const auto& k : couplings) {
    if (k.from.is_system() && !k.to.is_system()) set_one(k.to.component, k.to.index, find_slot(k.from));
  }
  for (const auto& step : system_->order().initialization) {
    if (step.action == InitializationStep::Action::SetInput) {
      set_one(step.component, step.variable, find_slot(couplings[step.coupling].from));
    } else {
      get_one(step.component, step.variable, find_slot(Port{step.component, step.variable}));
    }
  }
  for (auto& unit : units_) unit.instance.exit_initialization_mode();
  for (auto& unit : units_) get_outputs(unit);
}

bool SystemSimulation::refinement_active() const noexcept {
  for (const std::size_t slot : refine_slots_) {
    if (booleans_[slot] != fmi2::fmi2False) return true;
  }
  return false;
}

void SystemSimulation::communication_step(double time, double step_size) {
  if (algorithm_ == CouplingAlgorithm::GaussSeidel) {
    // Each unit steps on the newest values: those of the units before it in the order.
    for (const std::size_t u : order_) {
      auto& unit = units_[u];
      set_inputs(unit);
      unit.instance.do_step(time, step_size);
      get_outputs(unit);
    }
    return;
  }
  // Jacobi: every unit on the values of `time`; nothing is read before everyone has stepped.
  for (const std::size_t u : order_) set_inputs(units_[u]);
  for (const std::size_t u : order_) units_[u].instance.do_step(time, step_size);
  for (const std::size_t u : order_) get_outputs(units_[u]);
}

void SystemSimulation::step(double time, double step_size) {
  if (refine_step_ > 0.0 && refinement_active()) {
    const SubSteps sub_steps(time, step_size, refine_step_);
    sub_steps.for_each([this](double from, double size) { communication_step(from, size); });
    ++refined_steps_;
    sub_steps_ += sub_steps.count();
    return;
  }
  communication_step(time, step_size);
}

Sample SystemSimulation::sample() {
  auto copies = [&](Table table) {
    return std::span<const SampleCopy>(sample_copies_[static_cast<std::size_t>(table)]);
  };
  for (const auto& c : copies(Table::Real)) std::copy_n(reals_.begin() + c.from, c.count, numbers_.begin() + c.to);
  for (const auto& c : copies(Table::Integer)) {
    std::copy_n(integers_.begin() + c.from, c.count, numbers_.begin() + c.to);
  }
  for (const auto& c : copies(Table::Boolean)) {
    for (std::size_t i = 0; i < c.count; ++i) {
      numbers_[c.to + i] = booleans_[c.from + i] != fmi2::fmi2False ? 1.0 : 0.0;
    }
  }
  for (const auto& c : copies(Table::String)) {
    for (std::size_t i = 0; i < c.count; ++i) texts_[c.to + i] = strings_[c.from + i];
  }
  return Sample{channels_, numbers_, texts_};
}

void SystemSimulation::terminate() {
  for (auto& unit : units_) unit.instance.terminate();
}

}  // namespace dualcap::master
