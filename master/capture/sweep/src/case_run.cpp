#include "dualcap/sweep/case_run.hpp"

#include <cerrno>
#include <stdexcept>
#include <system_error>

#include "dualcap/master/algorithm/step_checks.hpp"
#include "dualcap/master/io/atomic_file.hpp"
#include "dualcap/sweep/parameter_table.hpp"
#include "dualcap/sweep/result_mat.hpp"
#include "dualcap/sweep/trajectory_csv.hpp"
#include "dualcap/scenario/run_summary.hpp"
#include "text.hpp"

namespace dualcap::sweep {
using master::write_file_atomically;

std::string case_manifest(const CaseSettings& s) {
  std::string j = "{\n";
  j += "  \"case\": " + std::to_string(s.paper.number) + ",\n";
  j += "  \"engine\": " + scenario::json_quoted(s.engine_name) + ",\n";
  j += "  \"run_on\": " + std::string(s.spec.options.stop_when_decided ? "false" : "true") + ",\n";
  j += "  \"paper\": {\"tracking_angle_deg\": " + text::number(s.paper.tracking_angle_deg) +
       ", \"speed_ratio\": " + text::number(s.paper.speed_ratio) +
       ", \"approach_speed\": " + text::number(s.paper.approach_speed) +
       ", \"outcome\": " + scenario::json_quoted(scenario::to_string(s.paper.paper_outcome)) +
       ", \"statement\": " + scenario::json_quoted(s.paper.paper_statement) + "},\n";
  j += "  \"set\": [";
  for (std::size_t i = 0; i < s.assignments.size(); ++i) j += (i ? ", " : "") + scenario::json_quoted(s.assignments[i]);
  j += "],\n  \"parameters\": {\n";
  const auto parameters = parameter_table().parameters();
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    j += "    " + scenario::json_quoted(parameters[i].name) + ": " + text::number(parameters[i].get(s.spec)) +
         (i + 1 < parameters.size() ? ",\n" : "\n");
  }
  return j + "  }\n}\n";
}

namespace {

// A successful run's files are all of the folder's: the figures of an earlier run (drawn again
// from the new files afterwards) and an earlier failed run's files would mix two runs.
void remove_earlier_run_files(const std::filesystem::path& dir) {
  for (const char* name : kCaseFigureFiles) std::filesystem::remove(dir / name);
  for (const char* name : kCaseFiles) std::filesystem::remove(master::failed_run_name(dir / name));
}

}  // namespace

CaseReport run_case(const CaseSettings& s) {
  if (!s.engine) throw std::invalid_argument("case: no engine");
  // Everything that can be checked before a file is touched: the spec, the output interval, the
  // engine (a bad --system).
  s.spec.validate();
  if (s.output_interval > 0.0) {
    master::check_output_interval(s.output_interval, s.spec.communication_step, "output interval");
  }
  const auto engine = s.engine();
  std::filesystem::create_directories(s.out_dir);
  CaseReport report;
  report.trajectory = s.out_dir / kCaseFiles[0];
  report.summary_json = s.out_dir / kCaseFiles[1];
  report.case_json = s.out_dir / kCaseFiles[2];
  report.trajectory_mat = s.out_dir / kCaseFiles[3];

  // The folder changes as one unit: the files of this run replace those of the last one only
  // once all of them are written; until then (a refusal, a failure, a signal) it is left as it
  // was. A run that fails along the way keeps its trajectory up to the failure beside them.
  TrajectoryCsv trajectory(report.trajectory, s.output_interval);
  std::vector<std::vector<double>> columns;  // the rows of trajectory.csv again, for trajectory.mat
  trajectory.keep_columns(&columns);
  try {
    report.summary = engine->run(s.spec, &trajectory);
  } catch (const std::exception& e) {
    if (trajectory.rows_written() == 0) throw;  // refused before its first point: nothing to keep
    const auto rows = trajectory.commit_failed_run();
    master::MatFile mat(report.trajectory_mat);
    write_trajectory_mat(mat, std::move(columns), nullptr);
    (void)mat.commit_failed_run();
    write_file_atomically(master::failed_run_name(report.case_json), case_manifest(s));
    throw std::runtime_error(std::string(e.what()) + "; the trajectory up to the failure is in " + rows.string() +
                             ", and the earlier results in " + s.out_dir.string() + " are left as they were");
  }
  master::AtomicFile case_file(report.case_json);
  case_file.write(case_manifest(s));
  master::AtomicFile summary_file(report.summary_json);
  summary_file.write(scenario::to_json(report.summary));
  trajectory.finish();
  master::MatFile mat(report.trajectory_mat);
  write_trajectory_mat(mat, std::move(columns), &report.summary);
  case_file.close();
  summary_file.close();
  mat.close();
  trajectory.commit();
  case_file.commit();
  summary_file.commit();
  mat.commit();
  remove_earlier_run_files(s.out_dir);
  report.trajectory_rows = trajectory.rows_written();
  return report;
}

}  // namespace dualcap::sweep
