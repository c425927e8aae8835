// dualcap reproduce: the paper's grid under Table 2 as printed and under each variant that tests
// a plausible cause of a difference (master/capture/reproduction), Cases 1-3 with their figures, the
// outcome maps, and DIR/REPRODUCTION.md comparing every statement of the paper with our results.
#include <signal.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <deque>
#include <filesystem>
#include <memory>
#include <optional>
#include <set>
#include <span>
#include <stdexcept>
#include <stop_token>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "arguments.hpp"
#include "run_engine_flags.hpp"
#include "spec_step_checks.hpp"
#include "sweep_design_flags.hpp"
#include "dualcap/master/io/atomic_file.hpp"
#include "dualcap/reproduction/report.hpp"
#include "dualcap/sweep/case_run.hpp"
#include "dualcap/master/io/signal_cleanup.hpp"
#include "dualcap/sweep/figures.hpp"
#include "dualcap/sweep/interruption.hpp"
#include "dualcap/sweep/sweep_runner.hpp"

namespace dualcap::cli {
namespace {

namespace fs = std::filesystem;

constexpr std::array kReproduceFlags{
    Flag{"--out", "DIR", Arity::One, "output directory (default: reproduction)"},
    Flag{"--variants", "LIST", Arity::One, "comma-separated variants, 'all' (default) or 'baseline' (Table 2 only); see --list-variants"},
    Flag{"--jobs", "N", Arity::One, "worker threads per sweep (default: all cores)"},
    kEngineFlag,
    kSystemFlag,
    kStrictFlag,
    Flag{"--grid", "FILE", Arity::One, "sweep this theta_h x K_h x V_h grid instead of the paper's 660 runs"},
    Flag{"--resume", "", Arity::Switch, "finish the sweeps already in DIR instead of refusing a used directory"},
    Flag{"--report-only", "", Arity::Switch, "run nothing: write REPRODUCTION.md from the finished sweeps in DIR (an unfinished one is refused)"},
    Flag{"--no-cases", "", Arity::Switch, "skip Cases 1-3 (their figures)"},
    Flag{"--no-figures", "", Arity::Switch, "no outcome maps and case figures"},
    Flag{"--draws", "N", Arity::One, "probability maps: runs per grid cell under the start's uncertainty (default 16)"},
    Flag{"--no-probability-maps", "", Arity::Switch, "skip the probability maps of the default reading"},
    kProgressFlag,
    Flag{"--list-variants", "", Arity::Switch, "list the variants with what each tests, and exit"},
};

constexpr CommandSyntax kReproduceSyntax{
    "reproduce", "", 0, 0,
    "Reproduces the paper's parametric analysis (Sec. 6): sweeps its grid (theta_h x K_h x V_h, 660\n"
    "runs) with Table 2 as printed and with each variant that tests a plausible cause of a\n"
    "difference (an off-centre target, Table 1's literal link, the normal-force law, link 3's\n"
    "centre of mass, the communication step, ...), runs Cases 1-3 with their figures, and writes\n"
    "DIR/REPRODUCTION.md: each statement of the paper beside what our sweeps give, marked\n"
    "reproduced or not, with the outcome counts per V_h and per theta_h. DIR/<variant>/ holds each\n"
    "sweep (sweep.csv, outcome maps) and its cases. SIGINT/SIGTERM/SIGHUP/SIGPIPE: no new run, sweep\n"
    "or case starts, the figure scripts are ended, the finished runs stay in DIR (--resume\n"
    "continues), exit status 128 + the signal (130/143/129/141).",
    kReproduceFlags};

std::string utc_now() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M UTC", &utc);
  return text;
}

void list_variants() {
  for (const reproduction::Variant& v : reproduction::paper_variants()) {
    std::string sets;
    for (const std::string& a : v.assignments) sets += " --set " + a;
    std::printf("%-22s %s\n%-22s %s\n", v.name.c_str(), v.cause.c_str(), "", sets.empty() ? "(defaults)" : sets.c_str() + 1);
  }
}

// The figure scripts run beside the next sweep: drawn one after the other they left a core idle
// for about a minute of the main job. They all run in one Python process (sweep::FigureServer),
// which starts the interpreter and imports matplotlib once instead of about twenty times. At
// most kPending jobs are waiting at a time, so that the figures do not fall far behind the
// sweeps; all are waited for before the report is written, and a failed one fails the command
// then.
class FigureQueue {
 public:
  // After `stop` the server is ended (SignalTerminatedChild::terminate_all) and the ends of its
  // jobs are not failures: the interruption is reported instead.
  explicit FigureQueue(std::stop_token stop) : stop_(std::move(stop)) {}
  void draw(const char* script, const std::vector<std::string>& arguments, std::string what) {
    if (what_.size() >= kPending) finish_oldest();
    server_.submit(script, arguments);
    what_.push_back(std::move(what));
  }
  void finish_all() {
    while (!what_.empty()) finish_oldest();
  }

 private:
  static constexpr std::size_t kPending = 2;
  void finish_oldest() {
    const std::string what = std::move(what_.front());
    what_.pop_front();
    const sweep::FigureRun figures = server_.wait_oldest();
    if (stop_.stop_requested()) return;
    if (!figures.made()) std::fprintf(stderr, "dualcap reproduce: %s: %s\n", what.c_str(), figures.message.c_str());
    if (figures.status == sweep::FigureRun::Status::failed) {
      throw std::runtime_error(what + ": the figure script failed");
    }
  }
  std::stop_token stop_;
  sweep::FigureServer server_;
  std::deque<std::string> what_;  // of each job the server has, oldest first
};

// The progress lines are flushed as they come. The signal watcher keeps SIGPIPE blocked, so a
// reader that went away (`reproduce | head -1`) shows as EPIPE here: it is turned into the
// process-directed SIGPIPE the watcher takes, and reproduce stops in order as for any signal,
// instead of running every sweep for nobody.
// Waits (briefly: the watcher wakes at once) for the stop, so that nothing new starts after it.
void flush_or_stop(const std::stop_token& stop) {
  if (std::fflush(stdout) == 0 || errno != EPIPE) return;
  kill(getpid(), SIGPIPE);
  for (int waited = 0; !stop.stop_requested() && waited < 1000; ++waited) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

struct Plan {
  fs::path out;
  std::string resume_command;  // this command to finish its sweeps: for a --report-only on unfinished ones
  std::shared_ptr<const sweep::Design> design;
  EngineChoice engine;
  unsigned jobs = 0;
  bool resume = false, cases = true, figures = true;
  sweep::ProgressMode progress = sweep::ProgressMode::automatic;
  std::stop_token stop{};  // SIGINT/SIGTERM/SIGHUP/SIGPIPE: no new run, sweep or case
};

// A sweep of the plan into `dir`: its engine, jobs, resume and progress.
sweep::SweepSettings sweep_settings(const Plan& plan, const fs::path& dir, std::shared_ptr<const sweep::Design> design) {
  sweep::SweepSettings settings;
  settings.out_dir = dir;
  settings.design = std::move(design);
  settings.engine = plan.engine.factory;
  settings.engine_name = plan.engine.name;
  settings.jobs = plan.jobs;
  settings.resume = plan.resume;
  settings.progress = plan.progress;
  settings.stop = plan.stop;
  return settings;
}

// A sweep's results, checked against the design it ran (sweep/row_check.hpp). --report-only
// reads sweeps it did not run: one that is not finished is refused with the command that
// finishes it, never reported as if its runs were the sweep's.
reproduction::SweepResults read_results(const Plan& plan, const std::string& sweep, const sweep::Design& design) {
  const fs::path table = plan.out / sweep / "sweep.csv";
  try {
    return reproduction::read_sweep_results(table, design);
  } catch (const reproduction::IncompleteSweepError& e) {
    throw std::invalid_argument(sweep + ": " + e.file().string() + " holds " + std::to_string(e.rows()) + " of the " +
                                std::to_string(e.runs()) + " runs; --report-only reports finished sweeps only: finish them with `" +
                                plan.resume_command + "`");
  }
}

// `dualcap reproduce` with these words, --resume instead of --report-only.
std::string resume_command(std::span<const std::string_view> words) {
  std::string command = "dualcap reproduce";
  for (std::string_view w : words) {
    if (w == "--report-only" || w == "--resume") continue;
    // Quoted for a shell when it holds anything but these (a path with a space, say).
    const bool plain = !w.empty() && w.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_./=,:+") ==
                                         std::string_view::npos;
    // Appended piece by piece (GCC 12 warns falsely on "'" + std::string at -O2: PR 105329).
    command += ' ';
    if (plain) {
      command += w;
      continue;
    }
    command += '\'';
    for (char c : w) {
      if (c == '\'') {
        command += "'\\''";
      } else {
        command += c;
      }
    }
    command += '\'';
  }
  return command + " --resume";
}

// The default reading's grid, each cell `draws` times under the start's uncertainty; the
// per-cell sweep and its maps in DIR/probability/. Nothing when interrupted.
std::optional<reproduction::ProbabilityMaps> run_probability_maps(const Plan& plan, const sweep::GridDesign& grid, std::size_t draws,
                                                   bool report_only, FigureQueue& figures) {
  const fs::path dir = plan.out / "probability";
  reproduction::ProbabilityMaps maps;
  maps.per_cell = draws;
  maps.draws = reproduction::start_uncertainty_description();
  maps.directory = "probability";
  const auto design = std::make_shared<sweep::PerCellDesign>(grid, reproduction::start_uncertainty(), draws, 1);
  if (!report_only) {
    const sweep::SweepReport r = sweep::run_sweep(sweep_settings(plan, dir, design));
    if (r.interrupted) return std::nullopt;
    if (!r.complete) throw std::runtime_error("probability maps: the sweep did not complete");
    maps.wall_seconds = r.wall_seconds;
    std::printf("reproduce: probability maps: %zu runs (%zu failed) in %.1f s with %u jobs\n", r.ran + r.already_done,
                r.failed, r.wall_seconds, r.jobs);
    flush_or_stop(plan.stop);
    if (plan.figures) figures.draw("probability_maps.py", {r.table.string(), "--out", dir.string()}, "probability maps");
  }
  maps.results = read_results(plan, "probability", *design);
  return maps;
}

// One variant's sweep (and cases); returns its wall time, nothing when interrupted (the sweep's
// finished runs are in its sweep.csv; a case in progress finishes first).
std::optional<double> run_variant(const Plan& plan, const reproduction::Variant& variant, FigureQueue& figures) {
  const fs::path dir = plan.out / variant.name;
  const auto assignments = sweep::parse_assignments(variant.assignments);
  sweep::SweepSettings settings = sweep_settings(plan, dir, plan.design);
  sweep::apply(settings.base, assignments);
  settings.assignments = variant.assignments;
  const sweep::SweepReport r = sweep::run_sweep(settings);
  if (r.interrupted) return std::nullopt;
  if (!r.complete) throw std::runtime_error(variant.name + ": the sweep did not complete");
  std::printf("reproduce: %s: %zu runs (%zu failed, %zu already done) in %.1f s with %u jobs\n", variant.name.c_str(),
              r.ran + r.already_done, r.failed, r.already_done, r.wall_seconds, r.jobs);
  flush_or_stop(plan.stop);
  if (plan.figures) figures.draw("outcome_maps.py", {r.table.string(), "--out", dir.string()}, variant.name);
  if (variant.with_cases && plan.cases) {
    for (const scenario::PaperCase& paper : scenario::kPaperCases) {
      if (plan.stop.stop_requested()) return std::nullopt;
      sweep::CaseSettings c;
      c.paper = paper;
      c.spec = sweep::RunSpec::paper_case(paper);
      sweep::apply(c.spec, assignments);
      c.assignments = variant.assignments;
      c.engine = plan.engine.factory;
      c.engine_name = plan.engine.name;
      c.out_dir = dir / ("case" + std::to_string(paper.number));
      const sweep::CaseReport report = sweep::run_case(c);
      std::printf("reproduce: %s case %d: %s at t = %.3f s (paper: %s)\n", variant.name.c_str(), paper.number,
                  scenario::to_string(report.summary.verdict.outcome), report.summary.verdict.time,
                  scenario::to_string(paper.paper_outcome));
      flush_or_stop(plan.stop);
      if (plan.figures) figures.draw("case_figures.py", {c.out_dir.string()}, variant.name + " case " + std::to_string(paper.number));
    }
  }
  return r.wall_seconds;
}

// REPRODUCTION.md counts outcomes per theta_h, K_h and V_h: a grid without one of them would run
// every sweep and only then fail, so it is refused before the first run.
void require_outcome_axes(const sweep::Design& grid, const std::string& source) {
  static constexpr std::array<std::pair<const char*, const char*>, 3> kAxes{
      {{"controller.control.tracking_angle", "theta_h"}, {"controller.control.speed_ratio", "K_h"}, {"V_h", "V_h"}}};
  for (const auto& [name, symbol] : kAxes) {
    bool found = false;
    for (const sweep::Parameter* p : grid.parameters()) found = found || p->name == name;
    if (!found) {
      throw UsageError("--grid " + source + ": REPRODUCTION.md compares the outcomes over theta_h x K_h x V_h, and the grid " +
                       "does not vary " + name + " (" + symbol + ")");
    }
  }
}

// The steps of every variant's runs, before the first sweep starts.
void check_variant_steps(const std::vector<reproduction::Variant>& variants, const sweep::Design& design) {
  std::set<std::string> warnings;
  for (const reproduction::Variant& v : variants) {
    sweep::RunSpec base;
    sweep::apply(base, sweep::parse_assignments(v.assignments));
    check_steps(base, design, false, warnings);
  }
  print_warnings("reproduce", warnings);
}

}  // namespace

int reproduce_main(std::span<const std::string_view> words) {
  const Arguments args = parse_arguments(kReproduceSyntax, words);
  if (args.help()) {
    std::fputs(help_text(kReproduceSyntax).c_str(), stdout);
    return 0;
  }
  if (args.has("--list-variants")) {
    list_variants();
    return 0;
  }
  const std::vector<reproduction::Variant> variants =
      reproduction::select_variants(args.value("--variants").value_or("all"));
  Plan plan{args.value("--out").value_or("reproduction"), resume_command(words), nullptr, engine_choice(args)};
  const auto grid_file = args.value("--grid");
  const auto grid = std::make_shared<sweep::GridDesign>(grid_file ? sweep::read_grid_file(*grid_file) : sweep::paper_grid());
  plan.design = grid;
  require_outcome_axes(*grid, grid_file.value_or("the paper's grid"));
  if (const auto jobs = args.whole_number("--jobs", 1, 1024)) plan.jobs = static_cast<unsigned>(*jobs);
  const std::size_t draws = args.whole_number("--draws", 1, sweep::kMaxRuns / grid->size()).value_or(16);
  plan.resume = args.has("--resume");
  plan.cases = !args.has("--no-cases");
  plan.figures = !args.has("--no-figures");
  plan.progress = progress_mode(args);
  // Every option is checked above, before the first of the sweeps runs.
  if (!args.has("--report-only")) check_variant_steps(variants, *grid);

  // Made before the sweeps' workers (they inherit its signal mask). A signal stops reproduce
  // the way it stops `dualcap sweep`: no new run, sweep or case, the figure scripts ended, every
  // finished run kept for --resume; a second signal ends it at once.
  const sweep::InterruptWatcher interrupts;
  plan.stop = interrupts.token();
  const std::stop_callback end_figures(plan.stop, [] { master::SignalTerminatedChild::terminate_all(); });
  const auto interrupted = [&] {
    std::fprintf(stderr,
                 "dualcap reproduce: interrupted by signal %d: the finished runs stay in %s; run the same command with "
                 "--resume to finish the rest\n",
                 interrupts.signal(), plan.out.c_str());
    return 128 + interrupts.signal();
  };

  FigureQueue figures(plan.stop);
  std::vector<reproduction::VariantResult> results;
  for (const reproduction::Variant& variant : variants) {
    if (plan.stop.stop_requested()) return interrupted();
    const std::optional<double> wall = args.has("--report-only") ? 0.0 : run_variant(plan, variant, figures);
    if (!wall) return interrupted();
    results.push_back(reproduction::evaluate(variant, read_results(plan, variant.name, *grid), *wall));
  }
  reproduction::ReportContext context{plan.engine.name, utc_now(),
                                      grid_file ? "the grid of " + *grid_file + " (" + grid->description() + ")"
                                                : "the paper's grid (" + std::to_string(grid->size()) + " runs per sweep)",
                                      plan.jobs, std::nullopt};
  if (!args.has("--no-probability-maps")) {
    if (plan.stop.stop_requested()) return interrupted();
    context.probability = run_probability_maps(plan, *grid, draws, args.has("--report-only"), figures);
    if (!context.probability) return interrupted();
  }
  figures.finish_all();
  if (plan.stop.stop_requested()) return interrupted();
  const fs::path report = plan.out / "REPRODUCTION.md";
  fs::create_directories(plan.out);
  master::write_file_atomically(report, reproduction::reproduction_report(context, results));
  std::printf("reproduce: wrote %s\n", report.c_str());
  return 0;
}

}  // namespace dualcap::cli
