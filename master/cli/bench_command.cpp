// dualcap bench: Case 3 over a simulated interval on each execution path, repeated, reported as
// medians with ratios against the in-process baseline measured in the same process.
#include <sys/resource.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "arguments.hpp"
#include "dualcap/scenario/direct_run.hpp"
#include "dualcap/scenario/paper_cases.hpp"

namespace dualcap::cli {
namespace {

constexpr std::array kFlags{
    Flag{"--repeat", "N", Arity::One, "runs per path; the median is reported (default 7)"},
    Flag{"--sim-time", "T", Arity::One, "simulated time per run in s (default 20)"},
};

constexpr CommandSyntax kSyntax{
    "bench", "", 0, 0,
    "Times Case 3 (theta_h 65 deg, K_h 7, V_h 0.25 m/s) on each path: (b) the physics libraries\n"
    "coupled in-process at the default 1 ms step, (c) the monolithic reference (contact inside the\n"
    "ODE, tight tolerance). Runs on past the outcome so every path simulates the same interval.\n"
    "Reports the median wall time, the real-time factor and the ratio to (b).",
    kFlags};

struct PathTiming {
  std::string name;
  std::vector<double> seconds;
  std::int64_t steps = 0;
  double median() const {
    std::vector<double> s = seconds;
    std::sort(s.begin(), s.end());
    return s[s.size() / 2];
  }
};

double peak_rss_mib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // Linux: kilobytes
}

}  // namespace

int bench_main(std::span<const std::string_view> words) {
  const Arguments args = parse_arguments(kSyntax, words);
  if (args.help()) {
    std::fputs(help_text(kSyntax).c_str(), stdout);
    return 0;
  }
  const int repeat = static_cast<int>(args.number("--repeat").value_or(7));
  const double sim_time = args.number("--sim-time").value_or(20.0);
  if (repeat < 1) throw UsageError("--repeat takes a whole number >= 1");
  if (!(sim_time > 0)) throw UsageError("--sim-time takes a time > 0");

  const scenario::PaperCase c = *scenario::paper_case(3);
  const direct::Scenario base =
      direct::Scenario::paper(c.tracking_angle_deg, c.speed_ratio, c.approach_speed);

  struct Path {
    const char* name;
    std::function<std::int64_t()> run;  // returns communication steps taken
  };
  auto run_direct_path = [&](const direct::Scenario& s, direct::ContactCoupling coupling) {
    scenario::RunOptions options;
    options.rules.end_time = sim_time;
    options.stop_when_decided = false;
    options.coupling = coupling;
    return scenario::run_direct(s, options).steps;
  };
  direct::Scenario reference = base;
  reference.integrator.relative_tolerance = 1e-11;
  reference.integrator.absolute_tolerance = 1e-13;
  const std::vector<Path> paths{
      {"(b) in-process, 1 ms", [&] { return run_direct_path(base, direct::ContactCoupling::sampled); }},
      {"(c) monolithic reference", [&] { return run_direct_path(reference, direct::ContactCoupling::continuous); }},
  };

  std::vector<PathTiming> timings;
  for (const Path& p : paths) {
    PathTiming t{p.name, {}, 0};
    for (int i = 0; i < repeat; ++i) {
      const auto start = std::chrono::steady_clock::now();
      t.steps = p.run();
      t.seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    timings.push_back(std::move(t));
  }

  const double baseline = timings.front().median();
  std::printf("Case 3, %g s simulated, median of %d runs\n\n", sim_time, repeat);
  std::printf("%-28s %12s %12s %14s %10s\n", "path", "median [s]", "per step", "real-time x", "ratio/(b)");
  for (const PathTiming& t : timings) {
    const double m = t.median();
    std::printf("%-28s %12.4f %9.2f us %14.1f %10.2f\n", t.name.c_str(), m,
                1e6 * m / static_cast<double>(t.steps), sim_time / m, m / baseline);
  }
  std::printf("\npeak RSS %.1f MiB\n", peak_rss_mib());
  return 0;
}

}  // namespace dualcap::cli
