// REPRODUCTION.md's ablation and robustness tables, on crafted sweep results.
#include <gtest/gtest.h>

#include <string>

#include "crafted_runs.hpp"
#include "dualcap/reproduction/report.hpp"

using namespace dualcap;
using namespace dualcap::reproduction;
using scenario::Outcome;

namespace {

RunResult run(std::size_t id, double theta, double k, double v, Outcome outcome, double time) {
  RunResult r = crafted::run(theta, k, v, outcome, time, {3, 3},
                             outcome == Outcome::capture ? scenario::Reason::grasp_held : scenario::Reason::end_time);
  r.run_id = id;
  return r;
}

// One sweep of n runs of one outcome at Case 3's point.
VariantResult sweep_of(const std::string& name, int captures, int escapes) {
  SweepResults s;
  for (int i = 0; i < captures; ++i) s.runs.push_back(run(s.runs.size(), 65, 7, 0.25, Outcome::capture, 4.0));
  for (int i = 0; i < escapes; ++i) s.runs.push_back(run(s.runs.size(), 65, 7, 0.25, Outcome::escape, 30.0));
  Variant v;
  v.name = name;
  return evaluate(v, s, 0.0);
}

ReportContext direct_context() {
  ReportContext c;
  c.engine = "direct";
  return c;
}

// The line that begins with `start`, searched from `from` on.
std::string line_with(const std::string& text, const std::string& start, std::size_t from = 0) {
  const auto at = text.find(start, from);
  if (at == std::string::npos) return "(missing: " + start + ")";
  return text.substr(at, text.find('\n', at) - at);
}

}  // namespace

TEST(Report, TheAblationGivesEachChoiceAloneAndRemoved) {
  const std::vector<VariantResult> results{sweep_of("table2", 5, 1), sweep_of("earlier", 1, 5),
                                           sweep_of("only_hold", 2, 4), sweep_of("without_hold", 4, 2)};
  const std::string report = reproduction_report(direct_context(), results);
  EXPECT_NE(report.find("## Ablation: each choice alone and removed"), std::string::npos);
  // Counts, then the statements held (of 9): Case 3 and "theta_h < 90 helps" need more than
  // one grid point, so only the Case 3 statement can hold here.
  const std::string none = line_with(report, "| none (`earlier`)");
  EXPECT_EQ(none.substr(0, none.find(" | ", 40)), "| none (`earlier`) / all (`table2`) | 1 / 0 / 5") << none;
  const std::string hold = line_with(report, "| hold |");
  EXPECT_EQ(hold.substr(0, 20), "| hold | 2 / 0 / 4 |") << hold;
  EXPECT_NE(hold.find(" | 4 / 0 / 2 | "), std::string::npos) << hold;
  // A choice whose variants were not run is shown as such.
  EXPECT_NE(line_with(report, "| mirror |").find("– | –"), std::string::npos);
}

TEST(Report, WithoutTheEarlierReadingThereIsNoAblation) {
  const std::string report = reproduction_report(direct_context(), {sweep_of("table2", 1, 0)});
  EXPECT_EQ(report.find("## Ablation"), std::string::npos);
}

TEST(Report, EachStatementIsJudgedOnEveryDrawOfTheStart) {
  // Two draws per cell of a one-cell grid (Case 3's point): draw 0 captures at 4 s, draw 1 escapes.
  ProbabilityMaps maps;
  maps.per_cell = 2;
  maps.draws = "x uniform in [0, 1]";
  maps.directory = "probability";
  maps.results.runs = {run(0, 65, 7, 0.25, Outcome::capture, 4.0), run(1, 65, 7, 0.25, Outcome::escape, 30.0)};
  ReportContext context = direct_context();
  context.probability = maps;
  const std::string report = reproduction_report(context, {sweep_of("table2", 1, 0)});
  const auto robust = report.find("of the 2 such grids");
  ASSERT_NE(robust, std::string::npos);
  EXPECT_EQ(line_with(report, "| Case 3 | ", robust), "| Case 3 | 1 | 0 | 1 |");
  // No run time in a report read back from the tables.
  EXPECT_NE(report.find("(`probability/sweep.csv`, 2 runs)"), std::string::npos);
}
