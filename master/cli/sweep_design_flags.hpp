// What a sweep runs, read from the command line: the design (grid file, the paper's grid, or
// Monte Carlo draws), the --set values and the engine. Shared by `dualcap sweep` and the
// `dualcap sweep-child` that --isolate starts per run, so a child runs exactly its parent's point.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "arguments.hpp"
#include "run_engine_flags.hpp"
#include "dualcap/sweep/monte_carlo.hpp"
#include "dualcap/sweep/sweep_runner.hpp"

namespace dualcap::cli {

inline constexpr Flag kGridFlag{"--grid", "FILE", Arity::One,
                                "grid file, one 'name = v1, v2, ...' or 'name = start:stop:step' per line (default: the paper's 660 runs)"};
inline constexpr Flag kSweepSetFlag{"--set", "NAME=VALUE", Arity::Repeated,
                                    "change a parameter of every run (names: --list-parameters)"};
inline constexpr Flag kMonteCarloFlag{"--monte-carlo", "N", Arity::One, "N runs drawn from the distributions of --dist instead of a grid"};
inline constexpr Flag kPerCellFlag{"--per-cell", "N", Arity::One,
                                   "run each grid cell N times with the draws of --dist on top (probability maps)"};
inline constexpr Flag kSeedFlag{"--seed", "S", Arity::One, "Monte Carlo seed (default 1)"};
inline constexpr Flag kDistFlag{"--dist", "FILE", Arity::One,
                                "distributions, one 'name = uniform a b | normal mu sigma | lognormal mu sigma' per line"};

inline constexpr Flag kProgressFlag{"--progress", "MODE", Arity::One,
                                    "auto (default: a bar on a terminal, lines otherwise), bar, lines or none"};

inline sweep::ProgressMode progress_mode(const Arguments& args) {
  const std::string mode = args.value("--progress").value_or("auto");
  if (mode == "auto") return sweep::ProgressMode::automatic;
  if (mode == "bar") return sweep::ProgressMode::bar;
  if (mode == "lines") return sweep::ProgressMode::lines;
  if (mode == "none") return sweep::ProgressMode::none;
  throw UsageError("--progress: \"" + mode + "\" is not auto, bar, lines or none");
}

// A count of runs: 1 .. sweep::kMaxRuns.
inline std::optional<std::uint64_t> run_count(const Arguments& args, std::string_view flag) {
  return args.whole_number(flag, 1, sweep::kMaxRuns);
}

// Fills the design, the base spec, the --set texts and the engine of `settings`.
inline void read_sweep_design(const Arguments& args, sweep::SweepSettings& settings) {
  const auto runs = run_count(args, "--monte-carlo");
  const auto per_cell = run_count(args, "--per-cell");
  if (runs && per_cell) throw UsageError("--monte-carlo and --per-cell exclude each other");
  if (per_cell) {
    const auto dist = args.value("--dist");
    if (!dist) throw UsageError("--per-cell needs --dist FILE");
    const auto grid_file = args.value("--grid");
    settings.design = std::make_shared<sweep::PerCellDesign>(
        sweep::GridDesign(grid_file ? sweep::read_grid_file(*grid_file) : sweep::paper_grid()),
        sweep::read_distribution_file(*dist), *per_cell, args.whole_number("--seed").value_or(1));
  } else if (runs) {
    if (args.has("--grid")) throw UsageError("--grid and --monte-carlo exclude each other");
    const auto dist = args.value("--dist");
    if (!dist) throw UsageError("--monte-carlo needs --dist FILE");
    settings.design = std::make_shared<sweep::MonteCarloDesign>(sweep::read_distribution_file(*dist), *runs,
                                                                args.whole_number("--seed").value_or(1));
  } else {
    if (args.has("--dist") || args.has("--seed")) throw UsageError("--dist and --seed go with --monte-carlo N or --per-cell N");
    const auto grid_file = args.value("--grid");
    settings.design = std::make_shared<sweep::GridDesign>(grid_file ? sweep::read_grid_file(*grid_file) : sweep::paper_grid());
  }
  const auto sets = args.values("--set");
  refuse_out_of_range_sets(sets);
  const auto assignments = sweep::parse_assignments(sets);
  for (const sweep::Assignment& a : assignments) {
    for (const sweep::Parameter* varied : settings.design->parameters()) {
      if (const auto variable = sweep::common_variable(*varied, *a.parameter)) {
        throw UsageError("--set " + a.parameter->name + ": the sweep varies " +
                         (varied == a.parameter ? std::string("it") : *variable + " (as " + varied->name + ")"));
      }
    }
  }
  settings.assignments.assign(sets.begin(), sets.end());
  sweep::apply(settings.base, assignments);
  validate_naming_sets(sweep::RunSpec{}, assignments, settings.base);
  EngineChoice engine = engine_choice(args);
  settings.engine = std::move(engine.factory);
  settings.engine_name = std::move(engine.name);
}

// The flags of read_sweep_design() as given, to hand to a child.
inline std::vector<std::string> sweep_design_words(const Arguments& args) {
  std::vector<std::string> words;
  for (const char* flag : {"--grid", "--monte-carlo", "--per-cell", "--seed", "--dist", "--engine", "--system"}) {
    if (const auto value = args.value(flag)) {
      words.emplace_back(flag);
      words.push_back(*value);
    }
  }
  if (args.has("--strict")) words.emplace_back("--strict");
  for (const std::string& set : args.values("--set")) {
    words.emplace_back("--set");
    words.push_back(set);
  }
  return words;
}

}  // namespace dualcap::cli
