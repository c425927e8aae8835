// `dualcap reproduce` run as a user runs it, on a 27-run grid through the paper's three case
// points: the sweeps and cases it writes, REPRODUCTION.md's verdicts (the same as the library's
// on the written tables), what we get for the cases, --report-only, and its refusals.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "dualcap/reproduction/report.hpp"
#include "support.hpp"

using namespace dualcap;
using namespace dualcap::reproduction;
using dualcap::sweep::support::ScratchDir;
namespace support = dualcap::sweep::support;

namespace {

constexpr const char* kCaseGrid =
    "controller.control.tracking_angle = 80, 75, 65\n"
    "controller.control.speed_ratio = 13, 1, 7\n"
    "V_h = 0.05, 0.1, 0.25\n";

support::ProcessResult run_dualcap(const std::vector<std::string>& arguments, const std::filesystem::path& cwd) {
  return support::run_process(DUALCAP_EXE, arguments, cwd);
}

// The summary table's row of one sweep.
std::string summary_row(const std::string& report, const std::string& variant) {
  const auto at = report.find("| `" + variant + "` |");
  if (at == std::string::npos) return "(missing)";
  return report.substr(at, report.find('\n', at) - at);
}

// The row as the library computes it from the table, with `same` as the comparison column.
std::string expected_row(const std::string& variant, const std::filesystem::path& table, const std::string& same) {
  Variant named;
  named.name = variant;
  const VariantResult r = evaluate(named, read_sweep_results(table), 0.0);
  const Tally& t = r.tallies.total;
  std::string row = "| `" + variant + "` | " + std::to_string(t.capture) + " / " + std::to_string(t.base_collision) +
                    " / " + std::to_string(t.escape) + " | " + std::to_string(t.first_contact_captures) + " | " + same +
                    " |";
  for (const Finding& f : r.findings) row += std::string(" ") + symbol(f.verdict) + " |";
  return row;
}

// Runs with the same outcome in two tables of one grid (rows in run-id order).
int same_outcomes(const std::filesystem::path& a, const std::filesystem::path& b) {
  const SweepResults x = read_sweep_results(a), y = read_sweep_results(b);
  int same = 0;
  for (std::size_t i = 0; i < std::min(x.runs.size(), y.runs.size()); ++i) same += x.runs[i].outcome == y.runs[i].outcome;
  return same;
}

}  // namespace

TEST(ReproduceCommand, SweepsCasesAndAReportThatMatchesTheTables) {
  ScratchDir dir("reproduce-cli");
  support::write_text(dir / "cases.grid", kCaseGrid);
  const auto r = run_dualcap({"reproduce", "--grid", "cases.grid", "--variants", "target_dx_m10mm", "--engine", "direct",
                              "--draws", "2", "--no-figures", "--progress", "none", "--jobs", "2", "--out", "out"},
                             dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const auto out = dir / "out";
  const std::string report = support::read_text(out / "REPRODUCTION.md");
  const auto baseline = out / "table2" / "sweep.csv", offset_table = out / "target_dx_m10mm" / "sweep.csv";
  ASSERT_TRUE(std::filesystem::exists(baseline));
  ASSERT_TRUE(std::filesystem::exists(offset_table));
  EXPECT_EQ(summary_row(report, "table2"), expected_row("table2", baseline, "–"));
  EXPECT_EQ(summary_row(report, "target_dx_m10mm"),
            expected_row("target_dx_m10mm", offset_table,
                         std::to_string(same_outcomes(offset_table, baseline)) + " of 27 (`table2`)"));
  for (const char* variant : {"table2", "target_dx_m10mm"}) {
    const auto table = out / variant / "sweep.csv";
    EXPECT_EQ(support::lines_of(support::read_text(table)).size(), 28u) << variant;  // header + 27 runs
    for (const char* c : {"case1", "case2", "case3"}) {  // the cases of the variants that have them
      EXPECT_EQ(std::filesystem::exists(out / variant / c / "summary.json"), variant == std::string("table2"))
          << variant << "/" << c;
    }
  }
  // What we get (REPRODUCTION.md explains it): under the default reading no run is captured at the
  // first contact; Case 3 is captured after repeated, alternating impacts, later than the paper's
  // "about 4 s" (9.2 s), so its statement holds partly.
  EXPECT_NE(summary_row(report, "table2").find("| `table2` | 12 / 0 / 15 | 0 | – |"), std::string::npos)
      << summary_row(report, "table2");
  const VariantResult table2 = evaluate(Variant{}, read_sweep_results(baseline), 0.0);
  EXPECT_EQ(table2.findings[2].key, "Case 3");
  EXPECT_EQ(table2.findings[2].verdict, Verdict::partly) << table2.findings[2].ours;
  EXPECT_EQ(table2.findings[3].key, "repeated impacts");
  EXPECT_EQ(table2.findings[3].verdict, Verdict::reproduced) << table2.findings[3].ours;
  EXPECT_NE(report.find("## The default reading\n"), std::string::npos);
  EXPECT_NE(report.find("## The score: every reading against the paper's statements"), std::string::npos);
  EXPECT_NE(report.find("## What the readings show"), std::string::npos);
  // The probability maps of the default reading: every cell of the grid, 2 draws each.
  EXPECT_NE(report.find("## Probability maps (the default reading)"), std::string::npos);
  EXPECT_EQ(support::lines_of(support::read_text(out / "probability" / "sweep.csv")).size(), 1u + 27u * 2u);
  EXPECT_NE(report.find("### `target_dx_m10mm`"), std::string::npos);

  // --report-only rewrites the report from the tables alone (no run, so no run times in it).
  std::filesystem::remove(out / "REPRODUCTION.md");
  const auto again = run_dualcap({"reproduce", "--grid", "cases.grid", "--variants", "target_dx_m10mm", "--report-only", "--draws", "2",
                                  "--engine", "direct", "--out", "out"},
                                 dir.path());
  ASSERT_EQ(again.exit_code, 0) << again.err;
  const std::string rewritten = support::read_text(out / "REPRODUCTION.md");
  EXPECT_EQ(summary_row(rewritten, "table2"), summary_row(report, "table2"));
  EXPECT_EQ(summary_row(rewritten, "target_dx_m10mm"), summary_row(report, "target_dx_m10mm"));

  // A second run into the same directory without --resume is refused by the sweep (nothing lost).
  const auto reuse = run_dualcap({"reproduce", "--grid", "cases.grid", "--variants", "baseline", "--engine", "direct",
                                  "--no-figures", "--no-cases", "--out", "out"},
                                 dir.path());
  EXPECT_NE(reuse.exit_code, 0);
  EXPECT_EQ(support::lines_of(support::read_text(out / "table2" / "sweep.csv")).size(), 28u);
}

// The figure scripts run beside the next sweep, and every one has ended before the command does:
// stand-in scripts (DUALCAP_FIGURES_DIR) that take a while and then leave a mark.
TEST(ReproduceCommand, EveryFigureScriptEndsBeforeTheCommandAndAFailedOneFailsIt) {
  ScratchDir dir("reproduce-figures");
  support::write_text(dir / "one.grid",
                      "controller.control.tracking_angle = 65\ncontroller.control.speed_ratio = 7\nV_h = 0.25\n");
  std::filesystem::create_directories(dir / "scripts");
  const std::string marks = "import os, sys, time\ntime.sleep(0.3)\nopen(os.path.join(sys.argv[-1], 'drawn-by-' + os.path.basename(sys.argv[0])), 'w').close()\n";
  support::write_text(dir / "scripts" / "outcome_maps.py", marks);
  support::write_text(dir / "scripts" / "case_figures.py", marks);
  support::write_text(dir / "scripts" / "probability_maps.py", marks);
  const std::map<std::string, std::string> env{{"DUALCAP_FIGURES_DIR", (dir / "scripts").string()}};
  const std::vector<std::string> args{"reproduce", "--grid", "one.grid", "--variants", "baseline", "--engine", "direct",
                                      "--draws", "1", "--progress", "none", "--out", "out"};
  const auto r = support::run_process(DUALCAP_EXE, args, dir.path(), env);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const auto out = dir / "out";
  EXPECT_TRUE(std::filesystem::exists(out / "table2" / "drawn-by-outcome_maps.py"));
  for (const char* c : {"case1", "case2", "case3"}) {
    EXPECT_TRUE(std::filesystem::exists(out / "table2" / c / "drawn-by-case_figures.py")) << c;
  }
  EXPECT_TRUE(std::filesystem::exists(out / "probability" / "drawn-by-probability_maps.py"));

  support::write_text(dir / "scripts" / "case_figures.py", "raise SystemExit(1)\n");
  std::vector<std::string> again = args;
  again.back() = "out2";
  const auto failed = support::run_process(DUALCAP_EXE, again, dir.path(), env);
  EXPECT_EQ(failed.exit_code, 1) << failed.out << failed.err;
  EXPECT_NE(failed.err.find("table2 case 1: the figure script failed"), std::string::npos) << failed.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out2" / "REPRODUCTION.md"));
}

// All the figure jobs of a reproduction are drawn by one Python process: DUALCAP_PYTHON is a
// wrapper that counts its starts, for five jobs (the outcome maps, three cases, the probability
// maps) of stand-in scripts of the real kind (main(argv) returns the status).
TEST(ReproduceCommand, DrawsEveryFigureFromOnePythonProcess) {
  ScratchDir dir("reproduce-one-python");
  support::write_text(dir / "one.grid",
                      "controller.control.tracking_angle = 65\ncontroller.control.speed_ratio = 7\nV_h = 0.25\n");
  std::filesystem::create_directories(dir / "scripts");
  const std::string marks =
      "import os, sys\n"
      "def main(argv):\n"
      "    open(os.path.join(argv[-1], 'drawn-by-' + os.path.basename(sys.argv[0])), 'w').close()\n"
      "    return 0\n";
  for (const char* script : {"outcome_maps.py", "case_figures.py", "probability_maps.py"}) {
    support::write_text(dir / "scripts" / script, marks);
  }
  support::write_text(dir / "python", "#!/bin/sh\necho started >> '" + (dir / "starts").string() +
                                          "'\nexec /usr/bin/python3 \"$@\"\n");
  std::filesystem::permissions(dir / "python", std::filesystem::perms::owner_all);
  const std::map<std::string, std::string> env{{"DUALCAP_FIGURES_DIR", (dir / "scripts").string()},
                                               {"DUALCAP_PYTHON", (dir / "python").string()}};
  const auto r = support::run_process(DUALCAP_EXE,
                                      {"reproduce", "--grid", "one.grid", "--variants", "baseline", "--engine", "direct",
                                       "--draws", "1", "--progress", "none", "--out", "out"},
                                      dir.path(), env);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "table2" / "drawn-by-outcome_maps.py"));
  for (const char* c : {"case1", "case2", "case3"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / "out" / "table2" / c / "drawn-by-case_figures.py")) << c;
  }
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "probability" / "drawn-by-probability_maps.py"));
  EXPECT_EQ(support::lines_of(support::read_text(dir / "starts")).size(), 1u) << "Python started once a job";
}

TEST(ReproduceCommand, RefusesBadInputWithOneMessage) {
  ScratchDir dir("reproduce-bad");
  const auto unknown = run_dualcap({"reproduce", "--variants", "nonsense", "--out", "o"}, dir.path());
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("unknown variant \"nonsense\""), std::string::npos) << unknown.err;
  const auto missing = run_dualcap({"reproduce", "--report-only", "--variants", "baseline", "--out", "empty"}, dir.path());
  EXPECT_NE(missing.exit_code, 0);
  EXPECT_NE(missing.err.find("sweep.csv"), std::string::npos) << missing.err;
  const auto jobs = run_dualcap({"reproduce", "--jobs", "0", "--out", "o"}, dir.path());
  EXPECT_EQ(jobs.exit_code, 2);
  // --draws is checked with the other options, before the first sweep runs.
  const auto draws = run_dualcap({"reproduce", "--draws", "0", "--engine", "direct", "--out", "o"}, dir.path());
  EXPECT_EQ(draws.exit_code, 2);
  EXPECT_NE(draws.err.find("--draws: \"0\" is not a whole number in 1 .. 151515"), std::string::npos) << draws.err;
  const auto list = run_dualcap({"reproduce", "--list-variants"}, dir.path());
  EXPECT_EQ(list.exit_code, 0);
  EXPECT_NE(list.out.find("target_dx_m10mm"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir / "o"));
}

// --report-only reports finished sweeps only: one cut short, or with a row no sweep writes, is
// refused in one line that names the sweep and the fix, and REPRODUCTION.md is left as it was.
TEST(ReproduceCommand, ReportOnlyRefusesAnUnfinishedOrSpoiledSweep) {
  ScratchDir dir("reproduce-report-only");
  support::write_text(dir / "two.grid",
                      "controller.control.tracking_angle = 65\ncontroller.control.speed_ratio = 7\nV_h = 0.1, 0.25\n");
  const std::vector<std::string> options{"--grid", "two.grid", "--variants", "baseline", "--engine", "direct",
                                         "--no-probability-maps", "--out", "out"};
  std::vector<std::string> words{"reproduce", "--no-cases", "--no-figures", "--progress", "none"};
  words.insert(words.end(), options.begin(), options.end());
  ASSERT_EQ(run_dualcap(words, dir.path()).exit_code, 0);
  const auto table = dir / "out" / "table2" / "sweep.csv";
  const std::string full = support::read_text(table);
  std::vector<std::string> report_only{"reproduce", "--report-only"};
  report_only.insert(report_only.end(), options.begin(), options.end());

  // One of the two runs (an interrupted sweep): refused, with the command that finishes it.
  const auto lines = support::lines_of(full);
  support::write_text(table, lines[0] + "\n" + lines[1] + "\n");
  auto before = support::snapshot(dir.path());
  const auto partial = run_dualcap(report_only, dir.path());
  EXPECT_EQ(partial.exit_code, 2);
  const std::string resume =
      "dualcap reproduce --grid two.grid --variants baseline --engine direct --no-probability-maps --out out --resume";
  EXPECT_EQ(partial.err, "dualcap reproduce: error: table2: out/table2/sweep.csv holds 1 of the 2 runs; --report-only reports "
                         "finished sweeps only: finish them with `" + resume + "`\n");
  EXPECT_EQ(support::snapshot(dir.path()), before);

  // A cut last row: refused as such, not reported as one run fewer.
  support::write_text(table, full.substr(0, full.size() - 10));
  before = support::snapshot(dir.path());
  const auto cut = run_dualcap(report_only, dir.path());
  EXPECT_EQ(cut.exit_code, 2);
  EXPECT_NE(cut.err.find("out/table2/sweep.csv:3: run 1: row: cut short"), std::string::npos) << cut.err;
  EXPECT_EQ(support::snapshot(dir.path()), before);

  // A row with an outcome no rule gives.
  support::write_text(table, support::with_field(full, 1, "outcome", "banana"));
  before = support::snapshot(dir.path());
  const auto banana = run_dualcap(report_only, dir.path());
  EXPECT_EQ(banana.exit_code, 2);
  EXPECT_EQ(banana.err, "dualcap reproduce: error: out/table2/sweep.csv:3: run 1: outcome: \"banana\" is not capture, "
                        "base_collision or escape (status ok)\n");
  EXPECT_EQ(support::snapshot(dir.path()), before);

  // The fix the refusal names finishes the sweep, and the report is written from both runs.
  support::write_text(table, lines[0] + "\n" + lines[1] + "\n");
  std::vector<std::string> fix{"reproduce", "--no-cases", "--no-figures", "--progress", "none", "--resume"};
  fix.insert(fix.end(), options.begin(), options.end());
  ASSERT_EQ(run_dualcap(fix, dir.path()).exit_code, 0);
  EXPECT_EQ(support::without_wall_time(support::read_text(table)), support::without_wall_time(full));
  EXPECT_EQ(run_dualcap(report_only, dir.path()).exit_code, 0);
}
