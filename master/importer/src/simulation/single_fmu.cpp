#include "dualcap/master/simulation/single_fmu.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "dualcap/master/input/setting_error.hpp"
#include "dualcap/master/model/value_text.hpp"

namespace dualcap::master {

using model::VariableType;

SingleFmuSimulation::SingleFmuSimulation(std::shared_ptr<const Fmu> fmu, SingleFmuSetup setup)
    : instance_(fmu, setup.instance_name.empty() ? fmu->co_simulation().model_identifier : setup.instance_name,
                setup.instance_options),
      start_values_(std::move(setup.start_values)),
      inputs_(std::move(setup.inputs)),
      tolerance_(setup.tolerance) {
  const auto& model = fmu->model();
  if (inputs_) {
    for (const auto& start : start_values_) {
      for (const auto& column : inputs_->columns()) {
        if (column.variable == start.variable) {
          throw SettingError(Setting::start_value, model.variables[start.variable].name,
                             "the input is also a column of the input table; give it one source");
        }
      }
    }
    player_.emplace(*inputs_, model);
  }

  std::vector<std::size_t> recorded;
  if (setup.recorded.empty()) {
    for (const auto& output : model.model_structure.outputs) recorded.push_back(output.variable);
  } else {
    for (const auto& name : setup.recorded) {
      const auto index = model.index_of(name);
      if (!index) {
        throw SettingError(Setting::recorded, "",
                           "no variable named " + model::in_quotes(name) + " in model " + model::in_quotes(model.model_name));
      }
      recorded.push_back(*index);
    }
  }
  std::size_t next_number = 0;
  std::size_t next_string = 0;
  for (const std::size_t index : recorded) {
    const auto& v = model.variables[index];
    Channel channel{v.name, v.type, v.unit, 0, v.description};
    if (v.type == VariableType::String) {
      channel.slot = next_string++;
      strings_.add(v.value_reference, channel.slot);
    } else {
      channel.slot = next_number++;
      switch (v.type) {
        case VariableType::Real: reals_.add(v.value_reference, channel.slot); break;
        case VariableType::Boolean: booleans_.add(v.value_reference, channel.slot); break;
        default: integers_.add(v.value_reference, channel.slot); break;
      }
    }
    channels_.push_back(std::move(channel));
  }
  numbers_.resize(next_number);
  texts_.resize(next_string);
}

bool SingleFmuSimulation::can_handle_variable_step() const {
  return instance_.fmu().co_simulation().can_handle_variable_communication_step_size;
}

void SingleFmuSimulation::initialize(double start, double stop) {
  instance_.setup_experiment(start, stop, tolerance_);
  apply_start_values(instance_, start_values_, StartPhase::Instantiated);
  instance_.enter_initialization_mode();
  apply_start_values(instance_, start_values_, StartPhase::Initialization);
  if (player_) player_->apply(instance_, start);
  instance_.exit_initialization_mode();
}

void SingleFmuSimulation::step(double time, double step_size) {
  // Inputs sampled at the start of the step and held over it (FMI 2.0 CS without
  // input derivatives).
  if (player_) player_->apply(instance_, time);
  instance_.do_step(time, step_size);
}

Sample SingleFmuSimulation::sample() {
  if (!reals_.vr.empty()) {
    instance_.get_real(reals_.vr, reals_.buffer);
    for (std::size_t i = 0; i < reals_.vr.size(); ++i) numbers_[reals_.slot[i]] = reals_.buffer[i];
  }
  if (!integers_.vr.empty()) {
    instance_.get_integer(integers_.vr, integers_.buffer);
    for (std::size_t i = 0; i < integers_.vr.size(); ++i) numbers_[integers_.slot[i]] = integers_.buffer[i];
  }
  if (!booleans_.vr.empty()) {
    instance_.get_boolean(booleans_.vr, booleans_.buffer);
    for (std::size_t i = 0; i < booleans_.vr.size(); ++i) {
      numbers_[booleans_.slot[i]] = booleans_.buffer[i] != fmi2::fmi2False ? 1.0 : 0.0;
    }
  }
  if (!strings_.vr.empty()) {
    instance_.get_string(strings_.vr, strings_.buffer);
    for (std::size_t i = 0; i < strings_.vr.size(); ++i) {
      texts_[strings_.slot[i]] = strings_.buffer[i] != nullptr ? std::string_view(strings_.buffer[i]) : std::string_view{};
    }
  }
  return Sample{channels_, numbers_, texts_};
}

void SingleFmuSimulation::terminate() { instance_.terminate(); }

RunSettings default_run_settings(const model::ModelDescription& model, std::optional<double> start,
                                 std::optional<double> stop, std::optional<double> step,
                                 std::optional<double> output_interval) {
  const auto& de = model.default_experiment;
  RunSettings settings;
  settings.start = start.value_or(de.start_time.value_or(0.0));
  settings.stop = stop.value_or(de.stop_time.value_or(settings.start + 1.0));
  settings.step = step.value_or(de.step_size.value_or((settings.stop - settings.start) / 500.0));
  settings.output_interval = output_interval;
  return settings;
}

}  // namespace dualcap::master
