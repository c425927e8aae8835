#include "command_table.hpp"

#include <array>

namespace dualcap::cli {

// Each handler lives in <name>_command.cpp. Adding a subcommand: its file, its declaration
// here, its row below.
int info_main(std::span<const std::string_view> words);
int simulate_main(std::span<const std::string_view> words);
int demo_main(std::span<const std::string_view> words);
int accuracy_main(std::span<const std::string_view> words);
int case_main(std::span<const std::string_view> words);
int sweep_main(std::span<const std::string_view> words);
int merge_main(std::span<const std::string_view> words);
int bench_main(std::span<const std::string_view> words);
int export_cross_check_main(std::span<const std::string_view> words);
int reproduce_main(std::span<const std::string_view> words);
int sweep_child_main(std::span<const std::string_view> words);

namespace {

constexpr std::array kSubcommands{
    Subcommand{"info", "show an FMU's variables, capabilities and default experiment", info_main},
    Subcommand{"simulate", "run an FMU (alone, driven by an input table) or a system (.ssd/.ssp) and write its results as CSV", simulate_main},
    Subcommand{"demo", "run the paper's Cases 1-3 in-process (libraries coupled directly) and print the outcomes", demo_main},
    Subcommand{"accuracy", "measure the co-simulation's coupling error against the monolithic reference", accuracy_main},
    Subcommand{"case", "run one of the paper's Cases 1-3: trajectory CSV, summary.json, snapshots, angular velocities, GIF", case_main},
    Subcommand{"sweep", "run a parametric sweep (default: the paper's 660 runs) in parallel into sweep.csv and outcome maps", sweep_main},
    Subcommand{"reproduce", "the paper's sweep under Table 2 and under each variant that tests a cause of a difference, Cases 1-3, maps and REPRODUCTION.md", reproduce_main},
    Subcommand{"merge", "combine the sweep.csv of --shard K/N runs into one table, checking for duplicate or missing runs", merge_main},
    Subcommand{"sweep-child", "one run of a sweep in a child process (internal, for sweep --isolate)", sweep_child_main, false},
    Subcommand{"export-cross-check", "write the three units in the FMI Cross-Check layout: FMU, Case 3 inputs, reference results, options, ReadMe", export_cross_check_main},
    Subcommand{"bench", "time Case 3 on each execution path (medians, ratios to the in-process baseline)", bench_main},
};

}  // namespace

std::span<const Subcommand> subcommands() { return kSubcommands; }

}  // namespace dualcap::cli
