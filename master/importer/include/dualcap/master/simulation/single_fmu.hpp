// One FMU run alone: start values (--set), inputs from a table (--input), the recorded
// variables (--variables, default all outputs). Names are resolved here, once; a step is then
// "set inputs at t, fmi2DoStep(t, h)" and a sample is one fmi2Get call per type.
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "dualcap/master/algorithm/simulation.hpp"
#include "dualcap/master/fmi/fmu.hpp"
#include "dualcap/master/fmi/instance.hpp"
#include "dualcap/master/input/input_table.hpp"
#include "dualcap/master/input/start_values.hpp"

namespace dualcap::master {

struct SingleFmuSetup {
  std::string instance_name;            // default: the model identifier
  std::vector<StartValue> start_values; // see input/start_values.hpp
  std::optional<InputTable> inputs;
  std::vector<std::string> recorded;    // variable names; empty: every output, in model order
  // For fmi2SetupExperiment (toleranceDefined); nothing: not defined, the FMU uses its own setting.
  std::optional<double> tolerance;
  InstanceOptions instance_options;
};

class SingleFmuSimulation final : public Simulation {
 public:
  // Instantiates; throws std::invalid_argument for an unknown recorded name, a start value
  // that conflicts with an input column, and LoadError when fmi2Instantiate fails.
  SingleFmuSimulation(std::shared_ptr<const Fmu> fmu, SingleFmuSetup setup);
  SingleFmuSimulation(const SingleFmuSimulation&) = delete;
  SingleFmuSimulation& operator=(const SingleFmuSimulation&) = delete;

  [[nodiscard]] std::span<const Channel> channels() const override { return channels_; }
  [[nodiscard]] bool can_handle_variable_step() const override;
  void initialize(double start, double stop) override;
  void step(double time, double step_size) override;
  [[nodiscard]] Sample sample() override;
  void terminate() override;

  [[nodiscard]] Instance& instance() noexcept { return instance_; }

 private:
  // Values of one base type read with one fmi2Get call, scattered to their channel slots.
  template <typename T>
  struct ReadPlan {
    std::vector<fmi2::fmi2ValueReference> vr;
    std::vector<std::size_t> slot;
    std::vector<T> buffer;
    void add(fmi2::fmi2ValueReference reference, std::size_t at) {
      vr.push_back(reference);
      slot.push_back(at);
      buffer.emplace_back();
    }
  };

  Instance instance_;
  std::vector<StartValue> start_values_;
  std::optional<InputTable> inputs_;
  std::optional<InputPlayer> player_;  // points into inputs_
  std::optional<double> tolerance_;
  std::vector<Channel> channels_;
  ReadPlan<fmi2::fmi2Real> reals_;
  ReadPlan<fmi2::fmi2Integer> integers_;
  ReadPlan<fmi2::fmi2Boolean> booleans_;
  ReadPlan<fmi2::fmi2String> strings_;
  std::vector<double> numbers_;
  std::vector<std::string_view> texts_;
};

// Start, stop and step from the FMU's DefaultExperiment where the caller gives none: start 0,
// stop start + 1, step (stop - start) / 500 when the FMU says nothing either.
[[nodiscard]] RunSettings default_run_settings(const model::ModelDescription& model,
                                               std::optional<double> start, std::optional<double> stop,
                                               std::optional<double> step,
                                               std::optional<double> output_interval);

}  // namespace dualcap::master
