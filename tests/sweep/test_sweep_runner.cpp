// Sweeps on a small grid: rows that agree with runs made here one by one, identical tables for
// 1 and 2 jobs, --resume after an interruption, failed runs recorded while the sweep carries on.
#include <gtest/gtest.h>

#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "dualcap/scenario/direct_run.hpp"
#include "dualcap/sweep/monte_carlo.hpp"
#include "dualcap/sweep/sweep_runner.hpp"
#include "dualcap/sweep/sweep_table.hpp"
#include "support.hpp"

using namespace dualcap;
using namespace dualcap::sweep;
using support::ScratchDir;

namespace {

std::vector<std::string> fields(const std::string& line) { return support::csv_fields(line); }

std::size_t column(const std::string& header, const std::string& name) {
  const auto names = fields(header);
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return i;
  }
  throw std::runtime_error("no column " + name);
}

}  // namespace

TEST(Sweep, EachRowIsTheOutcomeOfItsParametersRunAlone) {
  ScratchDir dir("sweep");
  const SweepReport r = run_sweep(support::small_sweep(dir / "out", 2));
  EXPECT_EQ(r.design_runs, 8u);
  EXPECT_EQ(r.ran, 8u);
  EXPECT_EQ(r.failed, 0u);
  EXPECT_TRUE(r.complete);
  const auto lines = support::lines_of(support::read_text(r.table));
  ASSERT_EQ(lines.size(), 9u);
  const std::string& header = lines[0];
  EXPECT_EQ(header,
            "run_id,controller.control.tracking_angle,controller.control.speed_ratio,V_h,outcome,reason_kind,arm,reason,capture_time,"
            "decided_time,end_time,impacts1,impacts2,final_target_omega,final_base_omega,max_normal_force,status,error,"
            "wall_time");
  int captures = 0, escapes = 0;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const auto f = fields(lines[i]);
    ASSERT_EQ(f.size(), 19u) << lines[i];
    EXPECT_EQ(std::stoul(f[0]), i - 1);  // sorted by run id
    // The same point run here, through the lead's API directly.
    direct::Setup s = direct::Setup::paper(std::stod(f[1]), std::stod(f[2]), std::stod(f[3]));
    s.control.grasp.rule = controller::CaptureRule::simultaneous_touch;  // as the small sweep
    s.initial.target_offset = Vec2::Zero();
    scenario::RunOptions options;
    options.rules.end_time = support::kSmallEndTime;
    const scenario::RunSummary expected = scenario::run_direct(s, options);
    EXPECT_EQ(f[column(header, "outcome")], scenario::to_string(expected.verdict.outcome)) << lines[i];
    EXPECT_EQ(f[column(header, "reason")], expected.verdict.reason);
    EXPECT_EQ(std::stod(f[column(header, "decided_time")]), expected.verdict.time);
    EXPECT_EQ(std::stoi(f[column(header, "impacts1")]), expected.impacts[0]);
    EXPECT_EQ(std::stod(f[column(header, "max_normal_force")]), expected.max_normal_force);
    EXPECT_EQ(f[column(header, "status")], "ok");
    const bool captured = expected.verdict.outcome == scenario::Outcome::capture;
    EXPECT_EQ(f[column(header, "capture_time")].empty(), !captured);
    captures += captured;
    escapes += expected.verdict.outcome == scenario::Outcome::escape;
  }
  // The grid was chosen to give both: V_h = 0.25 captures by 0.3 s, V_h = 0.1 does not.
  EXPECT_EQ(captures, 4);
  EXPECT_EQ(escapes, 4);
}

TEST(Sweep, OneAndTwoJobsGiveTheSameTable) {
  ScratchDir dir("sweep");
  const SweepReport one = run_sweep(support::small_sweep(dir / "one", 1));
  const SweepReport two = run_sweep(support::small_sweep(dir / "two", 2));
  EXPECT_EQ(one.jobs, 1u);
  EXPECT_EQ(two.jobs, 2u);
  const std::string a = support::read_text(one.table), b = support::read_text(two.table);
  EXPECT_EQ(support::without_wall_time(a), support::without_wall_time(b));
  EXPECT_NE(a.find("capture"), std::string::npos);
  EXPECT_EQ(support::read_text(dir / "one" / "sweep.json"), support::read_text(dir / "two" / "sweep.json"));
}

TEST(Sweep, ResumeAfterAStoppedSweepGivesTheUninterruptedTable) {
  ScratchDir dir("sweep");
  const std::string full = support::read_text(run_sweep(support::small_sweep(dir / "full", 2)).table);

  SweepSettings first = support::small_sweep(dir / "cut", 2);
  first.max_runs = 3;  // the test hook: stop after 3 runs, as a killed or time-limited job
  const SweepReport stopped = run_sweep(first);
  EXPECT_EQ(stopped.ran, 3u);
  EXPECT_FALSE(stopped.complete);
  EXPECT_EQ(support::lines_of(support::read_text(stopped.table)).size(), 4u);

  SweepSettings again = support::small_sweep(dir / "cut", 1);
  again.resume = true;
  const SweepReport resumed = run_sweep(again);
  EXPECT_EQ(resumed.already_done, 3u);
  EXPECT_EQ(resumed.ran, 5u);
  EXPECT_TRUE(resumed.complete);
  EXPECT_EQ(support::without_wall_time(support::read_text(resumed.table)), support::without_wall_time(full));
}

TEST(Sweep, ResumeAfterAKillInsideARowDropsThePartialRow) {
  ScratchDir dir("sweep");
  const SweepReport r = run_sweep(support::small_sweep(dir / "full", 2));
  const std::string full = support::read_text(r.table);
  // Killed while writing: the header, rows 0..4 and half of row 5, in completion order (here
  // reversed, as threads may finish them).
  const auto lines = support::lines_of(full);
  std::string cut = lines[0] + "\n";
  for (std::size_t i = 5; i >= 1; --i) cut += lines[i] + "\n";
  cut += lines[6].substr(0, lines[6].size() / 2);
  std::filesystem::create_directories(dir / "cut");
  support::write_text(dir / "cut" / "sweep.csv", cut);
  std::filesystem::copy_file(dir / "full" / "sweep.json", dir / "cut" / "sweep.json");

  SweepSettings again = support::small_sweep(dir / "cut", 2);
  again.resume = true;
  const SweepReport resumed = run_sweep(again);
  EXPECT_EQ(resumed.already_done, 5u);
  EXPECT_EQ(resumed.ran, 3u);
  EXPECT_EQ(support::without_wall_time(support::read_text(resumed.table)), support::without_wall_time(full));
}

TEST(Sweep, ResumeRefusesAnotherSweepsDirectory) {
  ScratchDir dir("sweep");
  (void)run_sweep(support::small_sweep(dir / "out", 2));
  // Without --resume an existing table is not overwritten.
  const auto refusal = [](const SweepSettings& s) -> std::optional<SweepDirectoryError> {
    try {
      (void)run_sweep(s);
    } catch (const SweepDirectoryError& e) {
      return e;
    }
    return std::nullopt;
  };
  const auto exists = refusal(support::small_sweep(dir / "out", 2));
  ASSERT_TRUE(exists);
  EXPECT_EQ(exists->kind(), SweepDirectoryError::Kind::table_exists);
  EXPECT_EQ(exists->file(), dir / "out" / "sweep.csv");
  // The library's words, and the CLI's with its flags.
  EXPECT_NE(std::string(exists->what()).find("exists: resuming finishes that sweep, or choose another output directory"),
            std::string::npos)
      << exists->what();
  EXPECT_NE(describe(*exists, {"--resume", "--out", "--set"}).find("exists: --resume finishes that sweep, or choose another --out"),
            std::string::npos);
  // Other --set values: sweep.json differs.
  SweepSettings other = support::small_sweep(dir / "out", 2);
  other.resume = true;
  other.assignments.push_back("contact.contact.friction=0.2");
  const auto differs = refusal(other);
  ASSERT_TRUE(differs);
  EXPECT_EQ(differs->kind(), SweepDirectoryError::Kind::manifest_differs);
  // Rows whose values are not the design's for their id.
  std::string table = support::read_text(dir / "out" / "sweep.csv");
  const auto at = table.find("\n3,65,");
  ASSERT_NE(at, std::string::npos) << table;
  table.replace(at, 6, "\n3,70,");
  support::write_text(dir / "out" / "sweep.csv", table);
  SweepSettings same = support::small_sweep(dir / "out", 2);
  same.resume = true;
  try {
    (void)run_sweep(same);
    ADD_FAILURE() << "resumed a table with foreign rows";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sweep.csv:5: run 3: controller.control.tracking_angle: 70, this sweep's design has 65"), std::string::npos) << e.what();
  }
}

TEST(Sweep, AFailedRunIsRecordedWithItsReasonAndTheSweepCarriesOn) {
  ScratchDir dir("sweep");
  const std::string grid = std::string(support::kSmallGrid) + "contact.contact.stiffness = 900, -1\n";
  const SweepReport r = run_sweep(support::small_sweep(dir / "out", 2, grid));
  EXPECT_EQ(r.ran, 16u);
  EXPECT_EQ(r.failed, 8u);
  EXPECT_TRUE(r.complete);
  const auto lines = support::lines_of(support::read_text(r.table));
  ASSERT_EQ(lines.size(), 17u);
  const std::string& header = lines[0];
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const auto f = fields(lines[i]);
    ASSERT_EQ(f.size(), fields(header).size()) << lines[i];
    const bool negative = f[column(header, "contact.contact.stiffness")] == "-1";
    EXPECT_EQ(f[column(header, "status")], negative ? "failed" : "ok") << lines[i];
    if (negative) {
      EXPECT_TRUE(f[column(header, "outcome")].empty());
      EXPECT_NE(f[column(header, "error")].find("stiffness"), std::string::npos) << lines[i];
    } else {
      EXPECT_FALSE(f[column(header, "outcome")].empty());
      EXPECT_TRUE(f[column(header, "error")].empty());
    }
  }
}

TEST(Sweep, MonteCarloSweepsAreReproducibleBySeed) {
  ScratchDir dir("sweep");
  const auto distributions = parse_distributions("plant.target.inertia = uniform 0.003 0.004\ncontact.contact.friction = lognormal -2.3 0.3\n", "d");
  const auto make = [&](const char* out, std::uint64_t seed, unsigned jobs) {
    SweepSettings s = support::small_sweep(dir / out, jobs);
    s.design = std::make_shared<MonteCarloDesign>(distributions, 6, seed);
    s.base = RunSpec::paper_case(*scenario::paper_case(3));
    s.base.options.rules.end_time = support::kSmallEndTime;
    return support::read_text(run_sweep(s).table);
  };
  const std::string a = make("a", 11, 1), b = make("b", 11, 2), c = make("c", 12, 2);
  EXPECT_EQ(support::without_wall_time(a), support::without_wall_time(b));
  EXPECT_NE(support::without_wall_time(a), support::without_wall_time(c));
  EXPECT_EQ(support::lines_of(a)[0].substr(0, 61), "run_id,plant.target.inertia,contact.contact.friction,outcome,");
}
