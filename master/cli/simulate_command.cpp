// dualcap simulate FILE.fmu|FILE.ssd|FILE.ssp [options]: one FMU alone, driven by --set start
// values and an --input table, or a system of FMUs (simulate_system.cpp); the results written
// as CSV in the FMI cross-check form.
#include <array>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "arguments.hpp"
#include "simulate_system.hpp"
#include "dualcap/master/algorithm/simulation.hpp"
#include "dualcap/master/fmi/fmu.hpp"
#include "dualcap/master/input/input_table.hpp"
#include "dualcap/master/input/start_values.hpp"
#include "dualcap/master/observer/csv_writer.hpp"
#include "dualcap/master/simulation/single_fmu.hpp"

namespace dualcap::cli {
namespace {

using namespace dualcap::master;

constexpr std::array kSimulateFlags{
    Flag{"--start", "T", Arity::One, "start time (default: DefaultExperiment startTime, else 0)"},
    Flag{"--stop", "T", Arity::One, "stop time (default: DefaultExperiment stopTime, else start + 1)"},
    Flag{"--step", "H", Arity::One, "communication step (default: DefaultExperiment stepSize, else (stop - start) / 500)"},
    Flag{"--output-interval", "H", Arity::One, "time between result rows, a multiple of the step (default: every step)"},
    Flag{"--set", "NAME=VALUE", Arity::Repeated, "start value of a parameter or input, applied before initialization"},
    Flag{"--input", "FILE.csv", Arity::One, "input table: first column time, one column per input (Reals linear, others held)"},
    Flag{"--output", "FILE.csv", Arity::One, "results file, FILE.mat for MATLAB (default: CSV to standard output)"},
    Flag{"--variables", "NAME", Arity::List, "variables to record (default: all outputs; a system's: its output connectors, else every component output)"},
    Flag{"--force", "", Arity::Switch, "run even when the step gives more than 1e7 communication steps"},
    Flag{"--tolerance", "TOL", Arity::One,
         "relative tolerance for fmi2SetupExperiment (toleranceDefined; default: none defined, each FMU uses its own)"},
    Flag{"--log-level", "LEVEL", Arity::One, "error, warning (default), info or debug (debug also turns on the FMU's debug logging)"},
    Flag{"--algorithm", "NAME", Arity::One, "system: gauss-seidel (default, in dependency order) or jacobi"},
    Flag{"--refine-while", "SIGNAL", Arity::Repeated, "system: use --refine-step while this Boolean (component.variable) is true"},
    Flag{"--refine-step", "H", Arity::One, "system: the finer communication step used while a --refine-while signal is true"},
    Flag{"--parameters", "FILE.ssv", Arity::One, "system: a parameter set (names component.variable) over the .ssd's bindings"},
    Flag{"--strict", "", Arity::Switch, "system: refuse a component input that no connection drives (default: a warning)"},
};

constexpr CommandSyntax kSimulateSyntax{
    "simulate", "FILE.fmu|FILE.ssd|FILE.ssp", 1, 1,
    "Runs an FMI 2.0 co-simulation FMU, or a system of FMUs described in SSP 1.0 (a SystemStructure.ssd\n"
    "or an .ssp archive), from start to stop with communication points start + n * step (the last\n"
    "step lands on the stop time) and writes \"time\" and the recorded variables as CSV. In a system,\n"
    "--set and --variables take component.variable names.",
    kSimulateFlags};

bool has_extension(const std::string& file, std::string_view extension) {
  return file.size() > extension.size() && std::string_view(file).substr(file.size() - extension.size()) == extension;
}

}  // namespace

int simulate_main(std::span<const std::string_view> words) {
  const Arguments args = parse_arguments(kSimulateSyntax, words);
  if (args.help()) {
    std::fputs(help_text(kSimulateSyntax).c_str(), stdout);
    return 0;
  }
  const std::string file = args.operands().front();
  LoadOptions options;
  if (const auto level = args.value("--log-level")) {
    const auto parsed = parse_log_level(*level);
    if (!parsed) throw UsageError("--log-level: \"" + *level + "\" is not error, warning, info or debug");
    options.logger = Logger(*parsed);
  }
  options.strict = args.has("--strict");
  if (has_extension(file, ".ssd") || has_extension(file, ".ssp")) return simulate_system(args, file, std::move(options));
  for (const auto flag : kSystemOnlyFlags) {
    if (args.has(flag)) throw UsageError(std::string(flag) + " applies to systems (.ssd/.ssp), not to a single FMU");
  }
  // Numbers are checked before the FMU is unpacked: a typo costs nothing.
  const auto start = args.number("--start");
  const auto stop = args.number("--stop");
  const auto step = args.number("--step");
  const auto output_interval = args.number("--output-interval");
  (void)tolerance_flag(args);
  refuse_output_over_inputs(args, file);

  const auto fmu = Fmu::load(file, std::move(options));
  const auto& model = fmu->model();

  SingleFmuSetup setup;
  setup.tolerance = tolerance_flag(args);
  for (const auto& assignment : args.values("--set")) setup.start_values.push_back(parse_start_value(model, assignment));
  if (const auto input = args.value("--input")) setup.inputs = InputTable::read(*input, model);
  const auto recorded = args.values("--variables");
  setup.recorded.assign(recorded.begin(), recorded.end());
  const RunSettings settings = default_run_settings(model, start, stop, step, output_interval);
  check_run_times(args, settings,
                  model.default_experiment.stop_time ? "the FMU's DefaultExperiment stopTime" : "start + 1, no stop time given");

  SingleFmuSimulation simulation(fmu, std::move(setup));
  run_writing_results(simulation, settings, args);
  return 0;
}

}  // namespace dualcap::cli
