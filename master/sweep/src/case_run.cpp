#include "dualcap/sweep/case_run.hpp"

#include <cerrno>
#include <stdexcept>
#include <system_error>

#include "dualcap/master/algorithm/step_checks.hpp"
#include "dualcap/master/io/atomic_file.hpp"
#include "dualcap/sweep/parameter_table.hpp"
#include "dualcap/sweep/trajectory_csv.hpp"
#include "dualcap/scenario/run_summary.hpp"
#include "text.hpp"

namespace dualcap::sweep {
namespace {

using master::write_file_atomically;

}  // namespace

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

CaseReport run_case(const CaseSettings& s) {
  if (!s.engine) throw std::invalid_argument("case: no engine");
  // Everything that can be checked before a file is touched: the spec, the output interval, the
  // engine (a bad --system). Every file is written atomically (master::AtomicFile), so a refused
  // or interrupted case leaves an earlier case's files in DIR as they were.
  s.spec.validate();
  if (s.output_interval > 0.0) {
    master::check_output_interval(s.output_interval, s.spec.scenario.communication_step, "output interval");
  }
  const auto engine = s.engine();
  std::filesystem::create_directories(s.out_dir);
  CaseReport report;
  report.trajectory = s.out_dir / "trajectory.csv";
  report.summary_json = s.out_dir / "summary.json";
  report.case_json = s.out_dir / "case.json";

  TrajectoryCsv trajectory(report.trajectory, s.output_interval);
  try {
    report.summary = engine->run(s.spec, &trajectory);
  } catch (...) {
    // A run that failed along the way keeps what was simulated up to the failure; one refused
    // before its first point (the engine's own checks) writes nothing.
    if (trajectory.rows_written() > 0) {
      trajectory.finish();
      write_file_atomically(report.case_json, case_manifest(s));
    }
    throw;
  }
  trajectory.finish();
  report.trajectory_rows = trajectory.rows_written();
  write_file_atomically(report.case_json, case_manifest(s));
  write_file_atomically(report.summary_json, scenario::to_json(report.summary));
  return report;
}

}  // namespace dualcap::sweep
