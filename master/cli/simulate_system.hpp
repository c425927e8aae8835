// dualcap simulate FILE.ssd|FILE.ssp: the system half of the simulate subcommand.
#pragma once

#include <optional>
#include <string>

#include "arguments.hpp"
#include "dualcap/master/algorithm/simulation.hpp"
#include "dualcap/master/fmi/fmu.hpp"

namespace dualcap::cli {

// Flags that only make sense for a system; simulate refuses them for a single FMU.
inline constexpr std::string_view kSystemOnlyFlags[] = {"--algorithm", "--refine-while", "--refine-step", "--parameters",
                                                        "--strict"};

// The run's times against each other before anything runs (FMU and system alike): a --start
// after the default stop time names where that stop time came from (`stop_source`), and the
// step must fit the run (master::check_step_fits_run; --force lifts the step-count limit).
void check_run_times(const Arguments& args, const master::RunSettings& settings, std::string_view stop_source);

// --tolerance: the relative tolerance handed to every unit's fmi2SetupExperiment with
// toleranceDefined (as FMPy's --relative-tolerance); nothing: each unit's DefaultExperiment
// tolerance. Refused unless finite and > 0.
std::optional<double> tolerance_flag(const Arguments& args);

// --output must not name a file the run reads (the FMU or system, --input, --parameters).
void refuse_output_over_inputs(const Arguments& args, const std::string& file);

// Runs `simulation`, writing its results to --output (else standard output). A failed run
// leaves --output as it was; its rows go to master::failed_run_name(--output), and the error
// says so.
void run_writing_results(master::Simulation& simulation, const master::RunSettings& settings, const Arguments& args);

int simulate_system(const Arguments& args, const std::string& file, master::LoadOptions options);

}  // namespace dualcap::cli
