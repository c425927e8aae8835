#include "dualcap/reproduction/sweep_results.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

#include "dualcap/sweep/row_check.hpp"
#include "dualcap/sweep/sweep_table.hpp"

namespace dualcap::reproduction {
namespace {

using scenario::Outcome;

// Column indices of the fields the comparison reads, found once from the header.
struct Columns {
  std::size_t tracking_angle, speed_ratio, approach_speed, outcome, reason_kind, arm, reason, decided_time, impacts1, impacts2,
      final_target_omega, status;
};

Columns find_columns(const std::vector<std::string>& header, const std::string& where) {
  const auto column = [&](std::string_view name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw std::runtime_error(where + ": no column " + std::string(name));
    return static_cast<std::size_t>(it - header.begin());
  };
  return {column("controller.control.tracking_angle"), column("controller.control.speed_ratio"), column("V_h"),
          column("outcome"),   column("reason_kind"), column("arm"), column("reason"),     column("decided_time"),
          column("impacts1"),  column("impacts2"),   column("final_target_omega"),
          column("status")};
}

template <typename T>
T parse(const std::string& text, const char* column, const std::string& where) {
  T value{};
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size()) {
    throw std::runtime_error(where + ": " + column + " \"" + text + "\" is not a number");
  }
  return value;
}

}  // namespace

std::optional<Outcome> parse_outcome(std::string_view text) {
  for (Outcome o : {Outcome::capture, Outcome::base_collision, Outcome::escape, Outcome::undecided}) {
    if (text == scenario::to_string(o)) return o;
  }
  return std::nullopt;
}

std::optional<RunResult> SweepResults::at(double tracking_angle_deg, double speed_ratio, double approach_speed) const {
  const auto same = [](double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b)); };
  for (const RunResult& r : runs) {
    if (same(r.tracking_angle_deg, tracking_angle_deg) && same(r.speed_ratio, speed_ratio) &&
        same(r.approach_speed, approach_speed)) {
      return r;
    }
  }
  return std::nullopt;
}

namespace {

SweepResults read_table(const std::filesystem::path& table, const sweep::Design* design) {
  const sweep::SweepTable file = sweep::read_sweep_table(table);
  const Columns c = find_columns(sweep::split_fields(file.header), table.string());
  sweep::check_rows(file, table, {.design = design});
  if (design && file.rows.size() != design->size()) throw IncompleteSweepError(table, file.rows.size(), design->size());
  SweepResults results;
  results.runs.reserve(file.rows.size());
  for (const sweep::SweepRow& row : file.rows) {
    const std::string where = table.string() + ": run " + std::to_string(row.id);
    const std::vector<std::string> f = sweep::split_fields(row.line);
    RunResult r;
    r.run_id = row.id;
    r.tracking_angle_deg = parse<double>(f[c.tracking_angle], "controller.control.tracking_angle", where);
    r.speed_ratio = parse<double>(f[c.speed_ratio], "controller.control.speed_ratio", where);
    r.approach_speed = parse<double>(f[c.approach_speed], "V_h", where);
    r.failed = f[c.status] != "ok";
    if (!r.failed) {
      const auto outcome = parse_outcome(f[c.outcome]);
      if (!outcome) throw std::runtime_error(where + ": unknown outcome \"" + f[c.outcome] + "\"");
      r.outcome = *outcome;
      r.reason_kind = scenario::parse_reason(f[c.reason_kind]);
      if (r.reason_kind == scenario::Reason::none) {
        throw std::runtime_error(where + ": unknown reason_kind \"" + f[c.reason_kind] + "\"");
      }
      r.arm = parse<int>(f[c.arm], "arm", where);
      r.reason = f[c.reason];
      r.decided_time = parse<double>(f[c.decided_time], "decided_time", where);
      r.impacts = {parse<int>(f[c.impacts1], "impacts1", where), parse<int>(f[c.impacts2], "impacts2", where)};
      r.final_target_spin = parse<double>(f[c.final_target_omega], "final_target_omega", where);
    }
    results.runs.push_back(std::move(r));
  }
  return results;
}

}  // namespace

IncompleteSweepError::IncompleteSweepError(std::filesystem::path file, std::size_t rows, std::size_t runs)
    : std::runtime_error(file.string() + " holds " + std::to_string(rows) + " of the " + std::to_string(runs) +
                         " runs of its sweep: finish the sweep before reporting on it"),
      file_(std::move(file)),
      rows_(rows),
      runs_(runs) {}

SweepResults read_sweep_results(const std::filesystem::path& table) { return read_table(table, nullptr); }

SweepResults read_sweep_results(const std::filesystem::path& table, const sweep::Design& design) {
  return read_table(table, &design);
}

}  // namespace dualcap::reproduction
