// dualcap sweep: the paper's 660-run grid (or a grid file, or Monte Carlo draws) on worker
// threads, recorded run by run in OUT/sweep.csv, then drawn as outcome maps.
#include <array>
#include <charconv>
#include <cstdio>
#include <memory>
#include <string>
#include <utility>

#include "arguments.hpp"
#include "run_engine_flags.hpp"
#include "dualcap/sweep/figures.hpp"
#include "dualcap/sweep/monte_carlo.hpp"
#include "dualcap/sweep/sweep_runner.hpp"

namespace dualcap::cli {
namespace {

constexpr std::array kFlags{
    Flag{"--out", "DIR", Arity::One, "output directory (default: sweep)"},
    Flag{"--jobs", "N", Arity::One, "worker threads (default: all cores)"},
    Flag{"--grid", "FILE", Arity::One, "grid file, one 'name = v1, v2, ...' or 'name = start:stop:step' per line (default: the paper's 660 runs)"},
    Flag{"--set", "NAME=VALUE", Arity::Repeated, "change a parameter of every run (names: --list-parameters)"},
    Flag{"--resume", "", Arity::Switch, "finish the sweep in DIR: skip the run ids already in DIR/sweep.csv"},
    Flag{"--shard", "K/N", Arity::One, "run only the ids with id % N == K - 1 (combine the shards with dualcap merge)"},
    Flag{"--monte-carlo", "N", Arity::One, "N runs drawn from the distributions of --dist instead of a grid"},
    Flag{"--seed", "S", Arity::One, "Monte Carlo seed (default 1)"},
    Flag{"--dist", "FILE", Arity::One, "distributions, one 'name = uniform a b | normal mu sigma | lognormal mu sigma' per line"},
    kEngineFlag,
    kSystemFlag,
    Flag{"--max-runs", "N", Arity::One, "stop after N runs (a time-limited job; --resume continues)"},
    Flag{"--progress", "MODE", Arity::One, "auto (default: a bar on a terminal, lines otherwise), bar, lines or none"},
    Flag{"--no-figures", "", Arity::Switch, "do not draw the outcome maps"},
    kListParametersFlag,
};

constexpr CommandSyntax kSyntax{
    "sweep", "", 0, 0,
    "Runs a parametric sweep and writes DIR/sweep.csv (one row per run, written as each run\n"
    "finishes, sorted by run id at the end), DIR/sweep.json (what was swept) and, for a sweep\n"
    "over theta_h x K_h x V_h, the outcome maps. Default: the paper's grid (Sec. 6.2), theta_h =\n"
    "90..45 deg step 5, K_h = 1..21 step 2, V_h = 0.05..0.30 m/s step 0.05: 660 runs.\n"
    "Grid and distribution files: master/sweep/README.md.",
    kFlags};

std::optional<std::uint64_t> whole_number(const Arguments& args, std::string_view flag) {
  const auto text = args.value(flag);
  if (!text) return std::nullopt;
  std::uint64_t value = 0;
  const auto [ptr, error] = std::from_chars(text->data(), text->data() + text->size(), value);
  if (text->empty() || error != std::errc() || ptr != text->data() + text->size()) {
    throw UsageError(std::string(flag) + ": \"" + *text + "\" is not a whole number >= 0");
  }
  return value;
}

sweep::ProgressMode progress_mode(const Arguments& args) {
  const std::string mode = args.value("--progress").value_or("auto");
  if (mode == "auto") return sweep::ProgressMode::automatic;
  if (mode == "bar") return sweep::ProgressMode::bar;
  if (mode == "lines") return sweep::ProgressMode::lines;
  if (mode == "none") return sweep::ProgressMode::none;
  throw UsageError("--progress: \"" + mode + "\" is not auto, bar, lines or none");
}

}  // namespace

int sweep_main(std::span<const std::string_view> words) {
  const Arguments args = parse_arguments(kSyntax, words);
  if (args.help()) {
    std::fputs(help_text(kSyntax).c_str(), stdout);
    return 0;
  }
  if (list_parameters_if_asked(args)) return 0;
  sweep::SweepSettings settings;
  settings.out_dir = args.value("--out").value_or("sweep");

  const auto runs = whole_number(args, "--monte-carlo");
  if (runs) {
    if (args.has("--grid")) throw UsageError("--grid and --monte-carlo exclude each other");
    const auto dist = args.value("--dist");
    if (!dist) throw UsageError("--monte-carlo needs --dist FILE");
    settings.design = std::make_shared<sweep::MonteCarloDesign>(sweep::read_distribution_file(*dist), *runs,
                                                                whole_number(args, "--seed").value_or(1));
  } else {
    if (args.has("--dist") || args.has("--seed")) throw UsageError("--dist and --seed go with --monte-carlo N");
    const auto grid_file = args.value("--grid");
    settings.design = std::make_shared<sweep::GridDesign>(grid_file ? sweep::read_grid_file(*grid_file) : sweep::paper_grid());
  }
  const auto sets = args.values("--set");
  const auto assignments = sweep::parse_assignments(sets);
  for (const sweep::Assignment& a : assignments) {
    for (const sweep::Parameter* varied : settings.design->parameters()) {
      if (varied == a.parameter) throw UsageError("--set " + a.parameter->name + ": the sweep varies it");
    }
  }
  settings.assignments.assign(sets.begin(), sets.end());
  sweep::apply(settings.base, assignments);
  EngineChoice engine = engine_choice(args);
  settings.engine = std::move(engine.factory);
  settings.engine_name = std::move(engine.name);
  if (const auto jobs = whole_number(args, "--jobs")) {
    if (*jobs == 0 || *jobs > 1024) throw UsageError("--jobs must be 1 .. 1024");
    settings.jobs = static_cast<unsigned>(*jobs);
  }
  settings.resume = args.has("--resume");
  if (const auto shard = args.value("--shard")) settings.shard = sweep::parse_shard(*shard);
  if (const auto max = whole_number(args, "--max-runs")) settings.max_runs = *max;
  settings.progress = progress_mode(args);

  const sweep::SweepReport r = sweep::run_sweep(settings);
  std::printf("sweep: %zu of %zu runs in this invocation (%zu failed), %zu already done; %.1f s with %u jobs\n", r.ran,
              r.shard_runs, r.failed, r.already_done, r.wall_seconds, r.jobs);
  std::printf("  wrote %s%s\n", r.table.c_str(), r.complete ? "" : " (incomplete: --resume finishes it)");
  std::fflush(stdout);
  if (args.has("--no-figures")) return 0;
  if (!r.complete || settings.shard.count > 1) {
    std::fprintf(stderr, "dualcap sweep: outcome maps skipped: %s\n",
                 r.complete ? "a shard (dualcap merge draws them)" : "the sweep is not complete");
    return 0;
  }
  const std::array<std::string, 3> figure_args{r.table.string(), "--out", settings.out_dir.string()};
  const auto figures = sweep::run_figure_script("outcome_maps.py", figure_args);
  if (!figures.made()) std::fprintf(stderr, "dualcap sweep: %s\n", figures.message.c_str());
  return figures.status == sweep::FigureRun::Status::failed ? 1 : 0;
}

}  // namespace dualcap::cli
