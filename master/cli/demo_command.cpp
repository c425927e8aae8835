// dualcap demo: the paper's three cases on the in-process path (the physics libraries coupled
// directly, no FMI), each printed as its outcome beside what the paper reports.
#include <array>
#include <cstdio>
#include <set>
#include <string>

#include "arguments.hpp"
#include "spec_step_checks.hpp"
#include "dualcap/scenario/direct_run.hpp"
#include "dualcap/scenario/paper_cases.hpp"

namespace dualcap::cli {
namespace {

constexpr std::array kDemoFlags{
    Flag{"--case", "N", Arity::One, "run only case N (1, 2 or 3); default: all three"},
    Flag{"--end", "T", Arity::One, "end time in s (default 30)"},
    Flag{"--step", "H", Arity::One, "communication step in s (default 0.001)"},
    Flag{"--run-on", "", Arity::Switch, "keep simulating to the end time after the outcome is decided"},
    kForceFlag,
};

constexpr CommandSyntax kDemoSyntax{
    "demo", "", 0, 0,
    "Runs the paper's Cases 1-3 (Sec. 6.1) with the plant, contact and controller libraries\n"
    "coupled in-process, and prints each outcome beside the paper's.",
    kDemoFlags};

}  // namespace

int demo_main(std::span<const std::string_view> words) {
  const Arguments args = parse_arguments(kDemoSyntax, words);
  if (args.help()) {
    std::fputs(help_text(kDemoSyntax).c_str(), stdout);
    return 0;
  }
  scenario::RunOptions options;
  if (const auto end = args.number("--end")) options.rules.end_time = *end;
  options.stop_when_decided = !args.has("--run-on");
  int only = 0;
  if (const auto n = args.number("--case")) {
    only = static_cast<int>(*n);
    if (only != *n || !scenario::paper_case(only)) throw UsageError("--case takes 1, 2 or 3");
  }

  std::set<std::string> warnings;
  check_step(args.number("--step").value_or(direct::Setup{}.communication_step), options.rules.end_time, args.has("--force"),
             warnings, {"--step", "--end"});
  print_warnings("demo", warnings);

  std::printf("%-5s %-22s %-15s %-9s %-8s %-9s %-9s  %s\n", "case", "theta_h K_h V_h", "outcome",
              "time [s]", "impacts", "w_t [r/s]", "w_b [r/s]", "paper");
  for (const scenario::PaperCase& c : scenario::kPaperCases) {
    if (only != 0 && c.number != only) continue;
    direct::Setup s = direct::Setup::paper(c.tracking_angle_deg, c.speed_ratio, c.approach_speed);
    if (const auto h = args.number("--step")) s.communication_step = *h;
    const scenario::RunSummary r = scenario::run_direct(s, options);
    char params[64];
    std::snprintf(params, sizeof params, "%g deg %g %g m/s", c.tracking_angle_deg, c.speed_ratio,
                  c.approach_speed);
    const std::string impacts = std::to_string(r.impacts[0]) + "+" + std::to_string(r.impacts[1]);
    std::printf("%-5d %-22s %-15s %-9.3f %-8s %-9.3f %-9.3f  %s (%s)\n", c.number, params,
                scenario::to_string(r.verdict.outcome), r.verdict.time, impacts.c_str(),
                r.final_target_spin, r.final_base_spin, scenario::to_string(c.paper_outcome),
                c.paper_statement);
    std::printf("      %s\n", r.verdict.reason.c_str());
  }
  return 0;
}

}  // namespace dualcap::cli
