// dualcap case 1|2|3: one of the paper's cases (Sec. 6.1), with --set changes, written as
// trajectory.csv, summary.json and case.json, and drawn (snapshots, angular velocities, GIF).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>

#include "arguments.hpp"
#include "run_engine_flags.hpp"
#include "spec_step_checks.hpp"
#include "dualcap/sweep/case_run.hpp"
#include "dualcap/sweep/figures.hpp"
#include "dualcap/sweep/parameter_table.hpp"

namespace dualcap::cli {
namespace {

constexpr std::array kCaseFlags{
    Flag{"--out", "DIR", Arity::One, "output directory (default: caseN)"},
    Flag{"--set", "NAME=VALUE", Arity::Repeated, "change a parameter (names: --list-parameters)"},
    Flag{"--run-on", "", Arity::Switch, "keep simulating to end_time once the outcome is decided (for the figures)"},
    kEngineFlag,
    kSystemFlag,
    kStrictFlag,
    Flag{"--output-interval", "H", Arity::One, "time between trajectory rows in s, a multiple of the step (default 0.005; 0: every communication point)"},
    Flag{"--no-figures", "", Arity::Switch, "write the CSV and JSON only"},
    kForceFlag,
    kListParametersFlag,
};

constexpr CommandSyntax kCaseSyntax{
    "case", "1|2|3", 0, 1,
    "Runs one of the paper's representative cases (Sec. 6.1) and writes into DIR: trajectory.csv\n"
    "(robot and target per output point), summary.json (outcome, reason, capture time, impacts,\n"
    "final angular velocities, max normal force), case.json (every parameter's value) and the\n"
    "figures snapshots.png, angular_velocity.png and animation.gif.",
    kCaseFlags};

}  // namespace

int case_main(std::span<const std::string_view> words) {
  const Arguments args = parse_arguments(kCaseSyntax, words);
  if (args.help()) {
    std::fputs(help_text(kCaseSyntax).c_str(), stdout);
    return 0;
  }
  if (list_parameters_if_asked(args)) return 0;
  if (args.operands().empty()) throw UsageError("missing 1|2|3");
  const std::string& number = args.operands().front();
  const auto paper = number.size() == 1 ? scenario::paper_case(number[0] - '0') : std::nullopt;
  if (!paper) throw UsageError("the case is 1, 2 or 3 (got \"" + number + "\")");

  sweep::CaseSettings settings;
  settings.paper = *paper;
  settings.spec = sweep::RunSpec::paper_case(*paper);
  const auto sets = args.values("--set");
  refuse_out_of_range_sets(sets);
  settings.assignments.assign(sets.begin(), sets.end());
  const auto assignments = sweep::parse_assignments(sets);
  sweep::apply(settings.spec, assignments);
  validate_naming_sets(sweep::RunSpec::paper_case(*paper), assignments, settings.spec);
  settings.spec.options.stop_when_decided = !args.has("--run-on");
  EngineChoice engine = engine_choice(args);
  settings.engine = std::move(engine.factory);
  settings.engine_name = engine.name;
  settings.out_dir = args.value("--out").value_or("case" + number);
  std::set<std::string> warnings;
  check_step(settings.spec, args.has("--force"), warnings);
  const double step = settings.spec.communication_step;
  if (const auto h = args.number("--output-interval")) {
    if (*h < 0) throw UsageError("--output-interval must be >= 0");
    settings.output_interval = *h;
  } else if (step > 0.0) {
    // The default interval rounded to the step's multiples (at least one step).
    settings.output_interval = std::max(1.0, std::round(settings.output_interval / step)) * step;
  }
  // simulate's rule: rows at whole multiples of the step (else they alternate, e.g. 2 ms / 1 ms).
  if (settings.output_interval > 0.0) {
    try {
      master::check_output_interval(settings.output_interval, step, "--output-interval");
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
  }
  print_warnings("case", warnings);

  const sweep::CaseReport report = sweep::run_case(settings);
  const auto& v = report.summary.verdict;
  // The triple as run: --set may have changed the case's own.
  const sweep::RunSpec& ran = settings.spec;
  std::printf("case %d (theta_h = %g deg, K_h = %g, V_h = %g m/s), engine %s: %s at t = %.3f s\n", paper->number,
              ran.value("controller.control.tracking_angle"), ran.value("controller.control.speed_ratio"),
              ran.value("plant.init.approach_speed"), engine.kind.c_str(), scenario::to_string(v.outcome), v.time);
  std::printf("  %s; impacts %d + %d; final omega target %.4f, base %.4f rad/s; max normal force %.3g N\n",
              v.reason.c_str(), report.summary.impacts[0], report.summary.impacts[1], report.summary.final_target_spin,
              report.summary.final_base_spin, report.summary.max_normal_force);
  std::printf("  paper: %s (%s)\n", scenario::to_string(paper->paper_outcome), paper->paper_statement);
  std::printf("  wrote %s (%ld rows), %s, %s\n", report.trajectory.c_str(), report.trajectory_rows,
              report.summary_json.c_str(), report.case_json.c_str());
  std::fflush(stdout);
  if (!args.has("--no-figures")) {
    const std::array<std::string, 1> figure_args{settings.out_dir.string()};
    const auto figures = sweep::run_figure_script("case_figures.py", figure_args);
    if (!figures.made()) std::fprintf(stderr, "dualcap case: %s\n", figures.message.c_str());
    if (figures.status == sweep::FigureRun::Status::failed) return 1;
  }
  return 0;
}

}  // namespace dualcap::cli
