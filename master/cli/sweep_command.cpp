// dualcap sweep: the paper's 660-run grid (or a grid file, or Monte Carlo draws) on worker
// threads, recorded run by run in OUT/sweep.csv, then drawn as outcome maps.
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <set>
#include <stdexcept>
#include <string>
#include <system_error>

#include "arguments.hpp"
#include "spec_step_checks.hpp"
#include "sweep_design_flags.hpp"
#include "dualcap/master/io/signal_cleanup.hpp"
#include "dualcap/sweep/figures.hpp"
#include "dualcap/sweep/interruption.hpp"
#include "dualcap/sweep/sweep_runner.hpp"

namespace dualcap::cli {
namespace {

constexpr std::array kSweepFlags{
    Flag{"--out", "DIR", Arity::One, "output directory (default: sweep)"},
    Flag{"--jobs", "N", Arity::One, "worker threads (default: all cores)"},
    kGridFlag,
    kSweepSetFlag,
    Flag{"--resume", "", Arity::Switch, "finish the sweep in DIR: skip the run ids already in DIR/sweep.csv"},
    Flag{"--shard", "K/N", Arity::One, "run only the ids with id % N == K - 1 (combine the shards with dualcap merge)"},
    kMonteCarloFlag,
    kPerCellFlag,
    kSeedFlag,
    kDistFlag,
    kEngineFlag,
    kSystemFlag,
    kStrictFlag,
    Flag{"--isolate", "", Arity::Switch, "each run in its own child process: a crashing FMU fails only its run (status failed, the signal as error)"},
    Flag{"--child-timeout", "S", Arity::One, "with --isolate: kill a run's child after S seconds and record the run as failed"},
    kForceFlag,
    Flag{"--max-runs", "N", Arity::One, "stop after N runs (a time-limited job; --resume continues)"},
    kProgressFlag,
    Flag{"--no-figures", "", Arity::Switch, "do not draw the outcome maps"},
    kListParametersFlag,
};

constexpr CommandSyntax kSweepSyntax{
    "sweep", "", 0, 0,
    "Runs a parametric sweep and writes DIR/sweep.csv (one row per run, written as each run\n"
    "finishes, sorted by run id at the end), DIR/sweep.json (what was swept) and, for a sweep\n"
    "over theta_h x K_h x V_h, the outcome maps. Default: the paper's grid (Sec. 6.2), theta_h =\n"
    "90..45 deg step 5, K_h = 1..21 step 2, V_h = 0.05..0.30 m/s step 0.05: 660 runs.\n"
    "Grid and distribution files: master/capture/sweep/README.md. SIGINT/SIGTERM/SIGHUP/SIGPIPE: no new\n"
    "run starts, the finished runs stay in sweep.csv (--resume continues), exit status 128 + the\n"
    "signal (130/143/129/141).",
    kSweepFlags};

// --isolate: the child runs this executable's `sweep-child` with the design's flags.
sweep::IsolationSettings isolation_settings(const Arguments& args) {
  sweep::IsolationSettings isolation;
  std::error_code error;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) throw std::runtime_error("--isolate: cannot find this executable (/proc/self/exe): " + error.message());
  isolation.child_command = {self.string(), "sweep-child", "--parent-pid", std::to_string(getpid())};
  for (std::string& word : sweep_design_words(args)) isolation.child_command.push_back(std::move(word));
  if (const auto timeout = args.number("--child-timeout")) {
    if (!(*timeout > 0.0)) throw UsageError("--child-timeout must be > 0 seconds");
    isolation.timeout_seconds = *timeout;
  }
  return isolation;
}

}  // namespace

int sweep_main(std::span<const std::string_view> words) {
  const Arguments args = parse_arguments(kSweepSyntax, words);
  if (args.help()) {
    std::fputs(help_text(kSweepSyntax).c_str(), stdout);
    return 0;
  }
  if (list_parameters_if_asked(args)) return 0;
  sweep::SweepSettings settings;
  settings.out_dir = args.value("--out").value_or("sweep");
  read_sweep_design(args, settings);
  std::set<std::string> warnings;
  check_steps(settings.base, *settings.design, args.has("--force"), warnings);
  print_warnings("sweep", warnings);
  if (const auto jobs = args.whole_number("--jobs", 1, 1024)) settings.jobs = static_cast<unsigned>(*jobs);
  settings.resume = args.has("--resume");
  if (const auto text = args.value("--shard")) {
    const auto shard = sweep::parse_shard(*text);
    if (!shard) throw std::invalid_argument("--shard: \"" + *text + "\" is not K/N with 1 <= K <= N");
    settings.shard = *shard;
  }
  if (const auto max = run_count(args, "--max-runs")) settings.max_runs = *max;
  settings.progress = progress_mode(args);
  if (args.has("--isolate")) {
    settings.isolation = isolation_settings(args);
  } else if (args.has("--child-timeout")) {
    throw UsageError("--child-timeout goes with --isolate");
  } else {
    // An FMU that crashes in a worker thread takes the whole sweep with it; a child does not.
    master::SignalCleanup::set_crash_advice("run the sweep with --isolate to keep going past a crashing FMU");
  }

  sweep::SweepReport r;
  int interrupted_by = 0;
  {
    // Made before the workers (they inherit its signal mask), gone before the figures: a
    // signal while they are drawn ends the command as usual.
    const sweep::InterruptWatcher interrupts;
    settings.stop = interrupts.token();
    r = sweep::run_sweep(settings);
    interrupted_by = interrupts.signal();
  }
  std::printf("sweep: %zu of %zu runs in this invocation (%zu failed), %zu already done; %.1f s with %u jobs\n", r.ran,
              r.shard_runs, r.failed, r.already_done, r.wall_seconds, r.jobs);
  if (std::filesystem::exists(r.table)) {
    std::printf("  wrote %s%s\n", r.table.c_str(), r.complete ? "" : " (incomplete: --resume finishes it)");
  } else {
    std::printf("  wrote nothing: no run finished\n");
  }
  std::fflush(stdout);
  if (r.interrupted) {
    std::fprintf(stderr, "dualcap sweep: interrupted by signal %d: %zu runs recorded in this invocation, --resume finishes the sweep\n",
                 interrupted_by, r.ran);
    return 128 + interrupted_by;
  }
  if (args.has("--no-figures")) return 0;
  if (!r.complete || settings.shard.count > 1) {
    std::fprintf(stderr, "dualcap sweep: outcome maps skipped: %s\n",
                 r.complete ? "a shard (dualcap merge draws them)" : "the sweep is not complete");
    return 0;
  }
  const std::array<std::string, 3> figure_args{r.table.string(), "--out", settings.out_dir.string()};
  // A per-cell design is drawn as probabilities per cell, any other as one outcome per run.
  const bool per_cell = dynamic_cast<const sweep::PerCellDesign*>(settings.design.get()) != nullptr;
  const auto figures = sweep::run_figure_script(per_cell ? "probability_maps.py" : "outcome_maps.py", figure_args);
  if (!figures.made()) std::fprintf(stderr, "dualcap sweep: %s\n", figures.message.c_str());
  return figures.status == sweep::FigureRun::Status::failed ? 1 : 0;
}

}  // namespace dualcap::cli
