// A System as a Simulation: one Instance per component, initialised together (couplings
// propagated in dependency order inside initialization mode), then stepped by Gauss-Seidel in
// the derived order (stepping_order.hpp) or by Jacobi (every unit on the values of t_n).
//
// Values travel through a signal table, one array per base type, allocated once: a unit's
// coupled and recorded outputs are read into their slots after it steps (one fmi2Get call per
// type), its coupled inputs gathered from the slots of their sources and set before it steps
// (one fmi2Set call per type). Value references are resolved here, once: the per-step path
// does no allocation (String signals excepted, when a string outgrows its buffer) and no
// string look-up.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "dualcap/master/algorithm/simulation.hpp"
#include "dualcap/master/fmi/instance.hpp"
#include "dualcap/master/system/system.hpp"

namespace dualcap::master {

enum class CouplingAlgorithm { GaussSeidel, Jacobi };

[[nodiscard]] std::string_view to_string(CouplingAlgorithm algorithm) noexcept;
// "gauss-seidel" or "jacobi"; nullopt otherwise.
[[nodiscard]] std::optional<CouplingAlgorithm> parse_coupling_algorithm(std::string_view text) noexcept;

// A finer communication step while any of the named Boolean signals is true at the start of a
// step (e.g. while in contact): the step is then cut into ceil(h / step) equal sub-steps, the
// last landing on the step's end. Observers still see the coarse points.
struct StepRefinement {
  std::vector<std::string> while_true;  // component.variable or system connectors, Boolean
  double step = 0.0;
};

struct SystemSetup {
  CouplingAlgorithm algorithm = CouplingAlgorithm::GaussSeidel;
  std::vector<SystemStartValue> start_values;  // --set: after (and over) the parameter bindings
  // Names to record; empty: the system's output connectors, or if it has none every output of
  // every component (in component order, then model order).
  std::vector<std::string> recorded;
  std::optional<StepRefinement> refinement;
  // Relative tolerance for every unit's fmi2SetupExperiment (toleranceDefined); nothing: not
  // defined, each unit uses its own setting (the plant's solver.rtol).
  std::optional<double> tolerance;
  InstanceOptions instance_options;
};

class SystemSimulation final : public Simulation {
 public:
  // Instantiates every component (instance name = component name). `system` must outlive the
  // simulation. Throws SettingError for an unknown recorded or refinement name, a refinement
  // signal that is not Boolean, a refinement step that is not finite and > 0 or a unit that
  // cannot change its step size; LoadError when an fmi2Instantiate fails.
  SystemSimulation(const System& system, SystemSetup setup);
  SystemSimulation(const SystemSimulation&) = delete;
  SystemSimulation& operator=(const SystemSimulation&) = delete;

  [[nodiscard]] std::span<const Channel> channels() const override { return channels_; }
  [[nodiscard]] bool can_handle_variable_step() const override;
  void initialize(double start, double stop) override;
  void step(double time, double step_size) override;
  [[nodiscard]] Sample sample() override;
  void terminate() override;

  [[nodiscard]] const System& system() const noexcept { return *system_; }
  [[nodiscard]] CouplingAlgorithm algorithm() const noexcept { return algorithm_; }
  [[nodiscard]] Instance& instance(std::size_t component) { return units_[component].instance; }
  // Communication steps that were cut into finer ones, and the sub-steps taken in them.
  [[nodiscard]] std::int64_t refined_steps() const noexcept { return refined_steps_; }
  [[nodiscard]] std::int64_t sub_steps() const noexcept { return sub_steps_; }

 private:
  enum class Table { Real, Integer, Boolean, String };
  struct Slot {
    Table table = Table::Real;
    std::size_t index = 0;
  };
  // One fmi2Get call: a unit's outputs of one type into consecutive slots of a table.
  struct Read {
    std::vector<fmi2::fmi2ValueReference> vr;
    std::size_t first = 0;
  };
  // One fmi2Set call: a unit's coupled inputs of one type, gathered from their sources' slots.
  template <typename T>
  struct Write {
    std::vector<fmi2::fmi2ValueReference> vr;
    std::vector<std::size_t> source;
    std::vector<T> buffer;
  };
  struct Unit {
    Instance instance;
    std::vector<StartValue> start_values;
    Read reals, integers, booleans, strings;
    std::vector<fmi2::fmi2String> string_buffer;
    Write<fmi2::fmi2Real> real_inputs;
    Write<fmi2::fmi2Integer> integer_inputs;
    Write<fmi2::fmi2Boolean> boolean_inputs;
    Write<fmi2::fmi2String> string_inputs;
  };

  // Setup, in the constructor's order.
  void instantiate_units(const InstanceOptions& options);
  void override_start_values(std::vector<SystemStartValue> start_values);
  void allocate_signal_table(std::span<const Port> recorded, std::span<const Port> refine);
  [[nodiscard]] std::vector<std::vector<std::size_t>> reads_per_unit(std::span<const Port> recorded,
                                                                     std::span<const Port> refine) const;
  void allocate_unit_reads(std::size_t component, std::span<const std::size_t> reads);
  void resolve_coupled_inputs();
  void resolve_channels(std::span<const Port> recorded);
  [[nodiscard]] Port source_of(const Port& port) const;  // a system output: the output driving it
  Slot slot_of(const Port& port);            // allocates a slot at setup
  [[nodiscard]] Slot find_slot(const Port& port) const;  // an existing one
  void set_inputs(Unit& unit);
  void get_outputs(Unit& unit);
  void set_one(std::size_t component, std::size_t variable, Slot from);
  void get_one(std::size_t component, std::size_t variable, Slot into);
  void communication_step(double time, double step_size);
  [[nodiscard]] bool refinement_active() const noexcept;

  const System* system_;
  CouplingAlgorithm algorithm_;
  std::vector<Unit> units_;
  std::vector<std::size_t> order_;
  // The signal table.
  std::vector<fmi2::fmi2Real> reals_;
  std::vector<fmi2::fmi2Integer> integers_;
  std::vector<fmi2::fmi2Boolean> booleans_;
  std::vector<std::string> strings_;
  std::vector<std::pair<Port, Slot>> slots_;  // setup only
  std::vector<std::pair<Port, model::Value>> system_values_;  // system inputs/parameters
  // Recording.
  std::vector<Channel> channels_;
  // The copies of channels from their slots: one list per table, so sample() runs four plain
  // loops instead of a switch per channel; neighbouring channels of neighbouring slots share one
  // entry (a system's outputs mostly follow its components' declarations).
  struct SampleCopy {
    std::size_t from = 0;   // into the slot's table
    std::size_t to = 0;     // into numbers_ (texts_ for strings)
    std::size_t count = 1;  // channels to, to+1, ... from slots from, from+1, ...
  };
  std::array<std::vector<SampleCopy>, 4> sample_copies_;  // indexed by Table
  std::vector<double> numbers_;
  std::vector<std::string_view> texts_;
  // Refinement.
  std::vector<std::size_t> refine_slots_;  // into booleans_
  double refine_step_ = 0.0;
  std::optional<double> tolerance_;  // for fmi2SetupExperiment (SystemSetup::tolerance)
  std::int64_t refined_steps_ = 0;
  std::int64_t sub_steps_ = 0;
};

}  // namespace dualcap::master
