#include "dualcap/sweep/result_mat.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <string_view>
#include <utility>

#include "dualcap/sweep/parameter_table.hpp"
#include "dualcap/sweep/trajectory_csv.hpp"
#include "text.hpp"

namespace dualcap::sweep {
namespace {

bool ends_with_any(std::string_view name, std::initializer_list<std::string_view> endings) {
  return std::any_of(endings.begin(), endings.end(), [&](std::string_view e) { return name.ends_with(e); });
}

// The unit and words of a trajectory column, from its name's pattern (trajectory_csv.cpp's list).
std::pair<std::string, std::string> trajectory_unit(std::string_view name) {
  if (name == "time") return {"s", "communication point"};
  if (name.starts_with("contact")) return {"1", "tip-sphere in contact with the target (0/1)"};
  if (name.starts_with("normal_force")) return {"N", "normal contact force of the arm's tip"};
  if (name == "base_distance") return {"m", "target disc to base (<= 0 touching)"};
  if (name == "phase") return {"1", "capture sequence phase (controller::Phase as a number)"};
  if (name.starts_with("impacts")) return {"1", "impacts of the arm's tip so far"};
  if (ends_with_any(name, {".vx", ".vy"})) return {"m/s", "velocity"};
  if (ends_with_any(name, {".omega", ".qd1", ".qd2", ".qd3"})) return {"rad/s", "angular rate"};
  if (ends_with_any(name, {".theta", ".q1", ".q2", ".q3"})) return {"rad", "angle"};
  return {"m", "position in the inertial frame"};
}

}  // namespace

std::vector<master::MatColumn> trajectory_mat_columns(std::vector<std::vector<double>> values) {
  const std::vector<std::string> names = trajectory_columns();
  std::vector<master::MatColumn> columns(names.size());
  for (std::size_t i = 0; i < names.size(); ++i) {
    auto [unit, words] = trajectory_unit(names[i]);
    columns[i] = {names[i], std::move(unit), std::move(words), false,
                  i < values.size() ? std::move(values[i]) : std::vector<double>{}, {}};
  }
  return columns;
}

void write_trajectory_mat(master::MatFile& file, std::vector<std::vector<double>> values,
                          const scenario::RunSummary* summary) {
  file.write_columns(trajectory_mat_columns(std::move(values)));
  if (summary == nullptr) return;
  const scenario::RunSummary& s = *summary;
  const std::vector<master::MatScalar> scalars{
      {"outcome", std::string(scenario::to_string(s.verdict.outcome))},
      {"reason_kind", std::string(scenario::to_string(s.verdict.reason_kind))},
      {"arm", static_cast<double>(s.verdict.arm)},
      {"reason", s.verdict.reason},
      {"decided_time", s.verdict.time},
      {"end_time", s.end_time},
      {"steps", static_cast<double>(s.steps)},
      {"impacts1", static_cast<double>(s.impacts[0])},
      {"impacts2", static_cast<double>(s.impacts[1])},
      {"initial_target_omega", s.initial_target_spin},
      {"final_target_omega", s.final_target_spin},
      {"final_base_omega", s.final_base_spin},
      {"max_normal_force", s.max_normal_force}};
  file.write_scalars("summary", scalars);
}

namespace {

bool text_column(std::string_view name) {
  return name == "outcome" || name == "reason_kind" || name == "reason" || name == "status" || name == "error";
}

std::pair<std::string, std::string> sweep_unit(std::string_view name) {
  if (const Parameter* p = parameter_table().find(name)) return {p->unit, p->description};
  if (name == "run_id") return {"1", "run number of the design"};
  if (name == "arm") return {"1", "arm that decided the outcome (0: none)"};
  if (name.ends_with("_time")) return {"s", std::string(name)};
  if (name.ends_with("_omega")) return {"rad/s", std::string(name)};
  if (name == "max_normal_force") return {"N", "largest normal contact force"};
  return {"", std::string(name)};
}

double number_or_nan(const std::string& field) {
  double value = std::numeric_limits<double>::quiet_NaN();
  if (field.empty()) return value;
  const auto [ptr, error] = std::from_chars(field.data(), field.data() + field.size(), value);
  if (error != std::errc() || ptr != field.data() + field.size()) return std::numeric_limits<double>::quiet_NaN();
  return value;
}

}  // namespace

void write_sweep_mat(const std::filesystem::path& file, const std::string& header, std::vector<SweepRow> rows) {
  std::stable_sort(rows.begin(), rows.end(), [](const SweepRow& a, const SweepRow& b) { return a.id < b.id; });
  const std::vector<std::string> names = text::csv_fields(header);
  std::vector<master::MatColumn> columns(names.size());
  for (std::size_t i = 0; i < names.size(); ++i) {
    auto [unit, words] = sweep_unit(names[i]);
    columns[i].name = names[i];
    columns[i].unit = std::move(unit);
    columns[i].description = std::move(words);
    columns[i].is_text = text_column(names[i]);
  }
  for (const SweepRow& row : rows) {
    const auto fields = text::csv_fields(row.line);  // read_sweep_table checked the count
    for (std::size_t i = 0; i < columns.size() && i < fields.size(); ++i) {
      if (columns[i].is_text) {
        columns[i].texts.push_back(fields[i]);
      } else {
        columns[i].numbers.push_back(number_or_nan(fields[i]));
      }
    }
  }
  master::MatFile out(file);
  out.write_columns(columns);
  out.commit();
}

}  // namespace dualcap::sweep
