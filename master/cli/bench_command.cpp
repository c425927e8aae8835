// dualcap bench: Case 3 over a simulated interval on each execution path, repeated, reported as
// medians with ratios against the in-process baseline measured in the same process.
#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <optional>
#include <set>
#include <string>
#include <system_error>
#include <vector>

#include "arguments.hpp"
#include "spec_step_checks.hpp"
#include "dualcap/master/algorithm/simulation.hpp"
#include "dualcap/master/ssp/system_package.hpp"
#include "dualcap/master/system/system.hpp"
#include "dualcap/master/system/system_simulation.hpp"
#include "dualcap/scenario/coupling_accuracy.hpp"
#include "dualcap/scenario/direct_run.hpp"
#include "dualcap/scenario/paper_cases.hpp"

namespace dualcap::cli {
namespace {

constexpr std::array kBenchFlags{
    Flag{"--repeat", "N", Arity::One, "runs per path; the median is reported (default 7)"},
    Flag{"--sim-time", "T", Arity::One, "simulated time per run in s (default 20)"},
    Flag{"--step", "H", Arity::One, "communication step of (a) and (b) in s (default 0.001)"},
    Flag{"--system", "FILE", Arity::One,
         "capture system for (a), .ssd or .ssp (default: capture/SystemStructure.ssd beside dualcap)"},
    kForceFlag,
    Flag{"--skip-fmu", "", Arity::Switch, "leave out path (a)"},
};

constexpr CommandSyntax kBenchSyntax{
    "bench", "", 0, 0,
    "Times Case 3 (theta_h 65 deg, K_h 7, V_h 0.25 m/s) on each path: (a) the three FMUs through\n"
    "the master (SystemSimulation, Gauss-Seidel), (b) the physics libraries coupled in-process at\n"
    "the same step and ordering, (c) the monolithic reference (contact inside the ODE, the\n"
    "accuracy table's tolerance). Runs on past the outcome so every path simulates the same\n"
    "interval; (c) stops at 1 s, before Case 3's fourth impact (the contact inside its right-hand\n"
    "side stalls the explicit solver at that tolerance there). Reports the median wall time, the time per\n"
    "communication step, the real-time factor, the per-step ratios to (b) and (c), and the peak\n"
    "resident set size.",
    kBenchFlags};

// With the contact inside the right-hand side, the reference's ERK at 1e-11 stalls during Case
// 3's fourth impact (ARK_TOO_MUCH_WORK at t = 1.265 s, also with 10^7 internal steps): it covers
// the first three impacts, the interval `dualcap accuracy` compares over (1 s).
constexpr double kReferenceEnd = 1.0;

struct PathTiming {
  std::string name;
  double sim_time = 0.0;
  std::vector<double> seconds;      // wall
  std::vector<double> cpu_seconds;  // this thread's CPU time: on a shared machine the wall time
                                    // also counts the time others held the core
  std::int64_t steps = 0;
  double median() const { return median_of(seconds); }
  double cpu_median() const { return median_of(cpu_seconds); }

  static double median_of(std::vector<double> s) {
    std::sort(s.begin(), s.end());
    return s[s.size() / 2];
  }
};

double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double peak_rss_mib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // Linux: kilobytes
}

// build/dualcap finds build/capture/SystemStructure.ssd (target capture_ssp) from its own path,
// so the command works from any working directory.
std::filesystem::path default_capture_system() {
  std::error_code error;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) return "capture/SystemStructure.ssd";
  return exe.parent_path() / "capture" / "SystemStructure.ssd";
}

// Path (a): the system is unpacked and checked once (as a sweep does); each run instantiates
// the three units, initialises and steps them - the cost of a run through the master.
class FmuPath {
 public:
  FmuPath(const std::filesystem::path& file, double step, double sim_time)
      : package_(master::ssp::SystemPackage::open(file)),
        system_(master::System::load(package_.structure())),
        settings_{0.0, sim_time, step, std::nullopt} {}

  std::int64_t run() const {
    master::SystemSetup setup;  // Gauss-Seidel, the system's output connectors recorded
    master::SystemSimulation simulation(system_, std::move(setup));
    return master::run(simulation, settings_, {}).steps;
  }

 private:
  master::ssp::SystemPackage package_;
  master::System system_;
  master::RunSettings settings_;
};

}  // namespace

int bench_main(std::span<const std::string_view> words) {
  const Arguments args = parse_arguments(kBenchSyntax, words);
  if (args.help()) {
    std::fputs(help_text(kBenchSyntax).c_str(), stdout);
    return 0;
  }
  const int repeat = static_cast<int>(args.whole_number("--repeat", 1, 1000).value_or(7));
  const double sim_time = args.number("--sim-time").value_or(20.0);
  const double step = args.number("--step").value_or(1e-3);
  if (!(sim_time > 0)) throw UsageError("--sim-time takes a time > 0");
  if (!(step > 0) || step > sim_time) throw UsageError("--step takes a time > 0 and <= --sim-time");
  std::set<std::string> warnings;
  check_step(step, sim_time, args.has("--force"), warnings, {"--step", "--sim-time"});
  print_warnings("bench", warnings);

  const scenario::PaperCase c = *scenario::paper_case(3);
  direct::Setup base = direct::Setup::paper(c.tracking_angle_deg, c.speed_ratio, c.approach_speed);
  base.communication_step = step;

  struct Path {
    const char* name;
    double sim_time;
    std::function<std::int64_t()> run;  // returns communication steps taken
  };
  auto run_direct_path = [&](const direct::Setup& s, direct::ContactCoupling coupling, double end) {
    scenario::RunOptions options;
    options.rules.end_time = end;
    options.stop_when_decided = false;
    options.coupling = coupling;
    return scenario::run_direct(s, options).steps;
  };
  direct::Setup reference = base;
  reference.integrator = scenario::reference_integrator(reference.integrator, 1e-11);

  std::optional<FmuPath> fmu;
  if (!args.has("--skip-fmu")) {
    const std::filesystem::path file = args.value("--system").value_or(default_capture_system().string());
    if (!std::filesystem::exists(file)) {
      throw UsageError("--system: no capture system at " + file.string() +
                       " (build the target capture_ssp, give --system FILE or --skip-fmu)");
    }
    fmu.emplace(file, step, sim_time);
  }

  std::vector<Path> paths;
  const double reference_time = std::min(sim_time, kReferenceEnd);
  if (fmu) paths.push_back({"(a) FMUs + master", sim_time, [&] { return fmu->run(); }});
  paths.push_back({"(b) in-process", sim_time,
                   [&] { return run_direct_path(base, direct::ContactCoupling::sampled, sim_time); }});
  paths.push_back({"(c) monolithic reference", reference_time, [&] {
                     return run_direct_path(reference, direct::ContactCoupling::continuous, reference_time);
                   }});

  std::vector<PathTiming> timings;
  for (const Path& p : paths) {
    PathTiming t{p.name, p.sim_time, {}, {}, 0};
    for (int i = 0; i < repeat; ++i) {
      const double cpu_start = thread_cpu_seconds();
      const auto start = std::chrono::steady_clock::now();
      t.steps = p.run();
      t.seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      t.cpu_seconds.push_back(thread_cpu_seconds() - cpu_start);
    }
    timings.push_back(std::move(t));
  }

  // Ratios per communication step: (c) covers a shorter interval when sim_time > kReferenceEnd.
  const PathTiming& direct_timing = timings[fmu ? 1 : 0];
  const double direct_step = direct_timing.median() / static_cast<double>(direct_timing.steps);
  const double direct_cpu_step = direct_timing.cpu_median() / static_cast<double>(direct_timing.steps);
  const double monolithic_step = timings.back().median() / static_cast<double>(timings.back().steps);
  std::printf("Case 3, %g s simulated ((c) %g s), step %g s, median of %d runs\n\n", sim_time, reference_time,
              step, repeat);
  std::printf("%-26s %11s %8s %12s %12s %10s %10s %12s %10s\n", "path", "median [s]", "steps", "per step",
              "real-time x", "ratio/(b)", "ratio/(c)", "CPU/step", "CPU/(b)");
  for (const PathTiming& t : timings) {
    const double m = t.median();
    const double steps = static_cast<double>(t.steps);
    const double per_step = m / steps;
    const double cpu_per_step = t.cpu_median() / steps;
    std::printf("%-26s %11.4f %8lld %9.2f us %12.1f %10.3f %10.3f %9.2f us %10.3f\n", t.name.c_str(), m,
                static_cast<long long>(t.steps), 1e6 * per_step, t.sim_time / m, per_step / direct_step,
                per_step / monolithic_step, 1e6 * cpu_per_step, cpu_per_step / direct_cpu_step);
  }
  std::printf("\npeak RSS %.1f MiB\n", peak_rss_mib());
  return 0;
}

}  // namespace dualcap::cli
