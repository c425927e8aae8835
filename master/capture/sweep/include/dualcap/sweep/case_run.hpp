// One case (a paper case with --set changes) with everything its figures need: OUT/trajectory.csv
// (TrajectoryCsv), OUT/summary.json (scenario::to_json), OUT/case.json (the case, the paper's
// statement, the engine and the value of every parameter of the table) and OUT/trajectory.mat
// (the trajectory and the summary for MATLAB: result_mat.hpp).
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
  std::filesystem::path trajectory, summary_json, case_json, trajectory_mat;
};

// The files a case writes into its folder, and the figures drawn from them (case_figures.py).
inline constexpr const char* kCaseFiles[] = {"trajectory.csv", "summary.json", "case.json", "trajectory.mat"};
inline constexpr const char* kCaseFigureFiles[] = {"snapshots.png", "angular_velocity.png", "animation.gif"};

// Writes the folder as one unit: all of kCaseFiles of this run replace those of an earlier run
// (whose figures, and whose failed run's files, are removed), or none of them do. Throws what
// the engine throws: std::invalid_argument for a bad spec (nothing written); for a run that
// fails along the way, std::runtime_error saying where its trajectory up to the failure is
// (trajectory.failed.csv, trajectory.failed.mat, case.failed.json) while the earlier results
// stay as they were.
[[nodiscard]] CaseReport run_case(const CaseSettings& settings);

[[nodiscard]] std::string case_manifest(const CaseSettings& settings);

}  // namespace dualcap::sweep
