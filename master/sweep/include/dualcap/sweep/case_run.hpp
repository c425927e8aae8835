// One case (a paper case with --set changes) with everything its figures need: OUT/trajectory.csv
// (TrajectoryCsv), OUT/summary.json (scenario::to_json) and OUT/case.json (the case, the
// paper's statement, the engine and the value of every parameter of the table).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "dualcap/scenario/paper_cases.hpp"
#include "dualcap/sweep/run_engine.hpp"

namespace dualcap::sweep {

struct CaseSettings {
  scenario::PaperCase paper;
  RunSpec spec;                          // RunSpec::paper_case(paper) with the --set values applied
  std::vector<std::string> assignments;  // the --set texts, for case.json
  EngineFactory engine;
  std::string engine_name = "direct";
  std::filesystem::path out_dir;
  double output_interval = 0.005;  // s between trajectory rows; 0: every communication point
};

struct CaseReport {
  scenario::RunSummary summary;
  long trajectory_rows = 0;
  std::filesystem::path trajectory, summary_json, case_json;
};

// Throws what the engine throws (std::invalid_argument for a bad spec, std::runtime_error for a
// failed run); the trajectory up to a failure is kept.
[[nodiscard]] CaseReport run_case(const CaseSettings& settings);

[[nodiscard]] std::string case_manifest(const CaseSettings& settings);

}  // namespace dualcap::sweep
