#include "simulate_system.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <variant>

#include "dualcap/master/algorithm/simulation.hpp"
#include "dualcap/master/algorithm/step_checks.hpp"
#include "dualcap/master/io/atomic_file.hpp"
#include "dualcap/master/model/value_text.hpp"
#include "dualcap/master/observer/csv_writer.hpp"
#include "dualcap/master/observer/mat_writer.hpp"
#include "dualcap/master/ssp/parse_system_structure.hpp"
#include "dualcap/master/ssp/system_package.hpp"
#include "dualcap/master/system/system.hpp"
#include "dualcap/master/system/system_simulation.hpp"

namespace dualcap::cli {

using namespace dualcap::master;

namespace {

// Start, stop and step where the command line gives none: the .ssd's DefaultExperiment and our
// annotation, else the smallest DefaultExperiment stepSize of the FMUs, else (stop - start)/500.
RunSettings system_run_settings(const System& system, const Arguments& args) {
  RunSettings settings;
  settings.start = args.number("--start").value_or(system.start_time().value_or(0.0));
  settings.stop = args.number("--stop").value_or(system.stop_time().value_or(settings.start + 1.0));
  std::optional<double> step = args.number("--step");
  if (!step) step = system.hints().step_size;
  if (!step) {
    for (const auto& c : system.components()) {
      if (const auto h = c.model().default_experiment.step_size) step = step ? std::min(*step, *h) : *h;
    }
  }
  settings.step = step.value_or((settings.stop - settings.start) / 500.0);
  settings.output_interval = args.number("--output-interval");
  return settings;
}

void log_order(const System& system, const SystemSimulation& simulation, const Logger& logger) {
  if (!logger.enabled(LogLevel::Info)) return;
  std::string text = "system " + model::in_quotes(system.name()) + ": " + std::string(to_string(simulation.algorithm()));
  text += simulation.algorithm() == CouplingAlgorithm::GaussSeidel ? ", stepping order " : ", units ";
  for (std::size_t i = 0; i < system.order().gauss_seidel.size(); ++i) {
    text += (i ? ", " : "") + system.components()[system.order().gauss_seidel[i]].name;
  }
  logger.log({LogLevel::Info, {}, {}, text});
  for (const std::size_t k : system.order().lagging) {
    const auto& c = system.couplings()[k];
    logger.log({LogLevel::Info, {}, {},
                "coupling " + system.name_of(c.from) + " -> " + system.name_of(c.to) + " (line " + std::to_string(c.line) +
                    ") runs against the stepping order: it delivers the previous step's value"});
  }
}

}  // namespace

void check_run_times(const Arguments& args, const RunSettings& settings, std::string_view stop_source) {
  if (args.has("--start") && !args.has("--stop") && settings.stop < settings.start) {
    throw UsageError("--start " + model::to_text(settings.start) + " is after the stop time " + model::to_text(settings.stop) +
                     " (" + std::string(stop_source) + "): give --stop too");
  }
  if (settings.stop < settings.start) return;  // the grid refuses it, naming both times
  check_step_fits_run(settings.stop - settings.start, settings.step, args.has("--force"),
                      {args.has("--step") ? "--step" : "the default step", "the run from start to stop", "--force"});
}

void refuse_output_over_inputs(const Arguments& args, const std::string& file) {
  const auto output = args.value("--output");
  if (!output) return;
  refuse_output_naming_input(*output, {file, args.value("--input").value_or(""), args.value("--parameters").value_or("")},
                             "--output");
}

namespace {

// --output FILE.mat (any case of the extension) writes MATLAB's format, anything else CSV.
bool mat_output(const std::string& file) {
  std::string extension = std::filesystem::path(file).extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return extension == ".mat";
}

}  // namespace

void run_writing_results(Simulation& simulation, const RunSettings& settings, const Arguments& args) {
  const auto output = args.value("--output");
  std::optional<CsvWriter> csv;
  std::optional<MatWriter> mat;
  Observer* writer = nullptr;
  if (output && mat_output(*output)) {
    writer = &mat.emplace(std::filesystem::path(*output));
  } else {
    writer = output ? &csv.emplace(std::filesystem::path(*output)) : &csv.emplace(stdout);
  }
  Observer* observers[] = {writer};
  try {
    run(simulation, settings, observers);
  } catch (const std::exception& e) {
    const std::filesystem::path& rows = mat ? mat->failed_rows() : csv->failed_rows();
    if (rows.empty()) throw;
    throw std::runtime_error(std::string(e.what()) + "; the rows up to the failure are in " + rows.string() +
                             ", and " + *output + " is left as it was");
  }
}

std::optional<double> tolerance_flag(const Arguments& args) {
  const auto tolerance = args.number("--tolerance");
  if (tolerance && !(std::isfinite(*tolerance) && *tolerance > 0.0)) {
    throw UsageError("--tolerance: " + master::model::to_text(*tolerance) + " is not a relative tolerance (finite and > 0)");
  }
  return tolerance;
}

// A physical parameter that several units declare under one name (the robot's geometry in the
// capture system's plant and controller, the base size in its contact unit) must have one value:
// a --set or a parameter set that changes one copy only is warned about (the run still goes:
// a system may mean it), naming every copy and its value.
void warn_disagreeing_copies(const System& system, const SystemSetup& setup, std::string_view command) {
  struct Copy {
    std::string component;
    double value;
  };
  std::map<std::pair<std::string, std::string>, std::vector<Copy>> copies;  // (name, unit) -> copies
  const auto components = system.components();
  for (std::size_t c = 0; c < components.size(); ++c) {
    const auto& variables = components[c].model().variables;
    for (std::size_t v = 0; v < variables.size(); ++v) {
      const auto& variable = variables[v];
      if (variable.causality != model::Causality::Parameter || variable.type != model::VariableType::Real) continue;
      std::optional<model::Value> value = variable.start;
      for (const auto& bound : components[c].start_values) {
        if (bound.variable == v) value = bound.value;
      }
      for (const auto& set : setup.start_values) {
        if (set.port == Port{c, v}) value = set.value;
      }
      if (!value || !std::holds_alternative<double>(*value)) continue;
      copies[{variable.name, variable.unit}].push_back({components[c].name, std::get<double>(*value)});
    }
  }
  for (const auto& [key, list] : copies) {
    if (list.size() < 2) continue;
    bool agree = true;
    for (const Copy& copy : list) agree = agree && copy.value == list.front().value;
    if (agree) continue;
    std::string values;
    for (const Copy& copy : list) {
      values += (values.empty() ? "" : ", ") + copy.component + "." + key.first + " = " + model::to_text(copy.value);
    }
    std::fprintf(stderr, "dualcap %.*s: warning: the copies of %s disagree (%s): units that declare one parameter "
                 "under one name mean one quantity; set every copy\n",
                 static_cast<int>(command.size()), command.data(), key.first.c_str(), values.c_str());
  }
}

int simulate_system(const Arguments& args, const std::string& file, LoadOptions options) {
  // Numbers are checked before anything is unpacked: a typo costs nothing.
  for (const auto* flag : {"--start", "--stop", "--step", "--output-interval", "--refine-step"}) (void)args.number(flag);
  if (args.has("--input")) {
    throw UsageError("--input drives the inputs of a single FMU; a system's inputs come from its connections, "
                     "its parameter bindings and --set");
  }
  SystemSetup setup;
  if (const auto name = args.value("--algorithm")) {
    const auto algorithm = parse_coupling_algorithm(*name);
    if (!algorithm) throw UsageError("--algorithm: \"" + *name + "\" is not gauss-seidel or jacobi");
    setup.algorithm = *algorithm;
  }
  const auto refine_step = args.number("--refine-step");
  const auto refine_signals = args.values("--refine-while");
  if (refine_step.has_value() != !refine_signals.empty()) {
    throw UsageError("--refine-while SIGNAL and --refine-step H go together");
  }
  refuse_output_over_inputs(args, file);

  const auto package = ssp::SystemPackage::open(file, options.limits, options.temp_parent);
  ssp::SystemStructure structure = package.structure();
  if (const auto output = args.value("--output")) {
    refuse_output_naming_input(*output, structure.files(), "--output");
  }
  if (const auto parameters = args.value("--parameters")) {
    ssp::ParameterBinding binding;
    binding.source = *parameters;
    binding.values = ssp::read_parameter_set(*parameters);
    structure.bindings.push_back(std::move(binding));  // after the .ssd's own: takes precedence
  }
  const System system = System::load(structure, options);
  if (!args.has("--algorithm") && system.hints().algorithm) {
    setup.algorithm = *parse_coupling_algorithm(*system.hints().algorithm);
  }
  setup.tolerance = tolerance_flag(args);
  for (const auto& assignment : args.values("--set")) setup.start_values.push_back(parse_system_start_value(system, assignment));
  warn_disagreeing_copies(system, setup, "simulate");
  const auto recorded = args.values("--variables");
  setup.recorded.assign(recorded.begin(), recorded.end());
  const RunSettings settings = system_run_settings(system, args);
  check_run_times(args, settings, system.stop_time() ? "the system's DefaultExperiment stopTime" : "start + 1, no stop time given");
  if (refine_step) {
    // A refinement step coarser than the step it refines would silently do nothing.
    if (!(*refine_step < settings.step)) {
      throw UsageError("--refine-step " + model::to_text(*refine_step) + " is not finer than the communication step " +
                       model::to_text(settings.step) + ": it must be smaller to refine anything");
    }
    setup.refinement = StepRefinement{{refine_signals.begin(), refine_signals.end()}, *refine_step};
  }

  SystemSimulation simulation(system, std::move(setup));
  log_order(system, simulation, options.logger);
  run_writing_results(simulation, settings, args);
  if (simulation.refined_steps() > 0 && options.logger.enabled(LogLevel::Info)) {
    options.logger.log({LogLevel::Info, {}, {},
                        std::to_string(simulation.refined_steps()) + " communication steps refined into " +
                            std::to_string(simulation.sub_steps()) + " sub-steps"});
  }
  return 0;
}

}  // namespace dualcap::cli
