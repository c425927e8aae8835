#include "dualcap/sweep/case_run.hpp"

#include <cerrno>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include "dualcap/sweep/parameter_table.hpp"
#include "dualcap/sweep/trajectory_csv.hpp"
#include "dualcap/scenario/run_summary.hpp"
#include "text.hpp"

namespace dualcap::sweep {
namespace {

void write_text(const std::filesystem::path& file, const std::string& content) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << content;
  if (!out.flush()) throw std::runtime_error("cannot write " + file.string() + ": " + std::generic_category().message(errno));
}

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
  s.spec.validate();  // before any file is written
  std::filesystem::create_directories(s.out_dir);
  CaseReport report;
  report.trajectory = s.out_dir / "trajectory.csv";
  report.summary_json = s.out_dir / "summary.json";
  report.case_json = s.out_dir / "case.json";
  write_text(report.case_json, case_manifest(s));

  const auto engine = s.engine();
  TrajectoryCsv trajectory(report.trajectory, s.output_interval);
  try {
    report.summary = engine->run(s.spec, &trajectory);
  } catch (...) {
    trajectory.finish();  // keep what was simulated up to the failure
    throw;
  }
  trajectory.finish();
  report.trajectory_rows = trajectory.rows_written();
  write_text(report.summary_json, scenario::to_json(report.summary));
  return report;
}

}  // namespace dualcap::sweep
