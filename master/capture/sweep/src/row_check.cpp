#include "dualcap/sweep/row_check.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <initializer_list>
#include <optional>
#include <span>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "dualcap/scenario/outcome.hpp"
#include "text.hpp"

namespace dualcap::sweep {
namespace {

using scenario::Outcome;
using scenario::Reason;

// The columns after the parameters, as sweep_header() writes them (one source of their names).
const std::vector<std::string>& result_columns() {
  static const std::vector<std::string> columns = [] {
    std::vector<std::string> all = text::csv_fields(sweep_header({}));
    all.erase(all.begin());  // run_id
    return all;
  }();
  return columns;
}

// Their positions after the parameters: the order of format_row().
enum Column : std::size_t {
  outcome, reason_kind, arm, reason, capture_time, decided_time, end_time, impacts1, impacts2, final_target_omega,
  final_base_omega, max_normal_force, status, error, wall_time
};

std::optional<double> finite_number(const std::string& text) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

bool whole_number(const std::string& text) {
  unsigned long long value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return !text.empty() && error == std::errc() && end == text.data() + text.size();
}

// The reasons the outcome rules (scenario/outcome.cpp) give each outcome.
std::span<const Reason> reasons_of(Outcome o) {
  static constexpr Reason capture[] = {Reason::grasp_held, Reason::simultaneous_touch};
  static constexpr Reason base[] = {Reason::base_touched};
  static constexpr Reason escape[] = {Reason::target_out_of_reach, Reason::arm_singular, Reason::arm_cannot_reach,
                                      Reason::end_time};
  switch (o) {
    case Outcome::capture: return capture;
    case Outcome::base_collision: return base;
    case Outcome::escape: return escape;
    case Outcome::undecided: break;
  }
  return {};
}

std::string quoted(const std::string& text) { return "\"" + text + "\""; }

// One row's checks; `fail` throws the RowError for a field.
class RowChecker {
 public:
  RowChecker(const std::filesystem::path& file, const std::vector<std::string>& header, const SweepRow& row,
             std::size_t parameters)
      : file_(file), header_(header), row_(row), fields_(text::csv_fields(row.line)), first_result_(1 + parameters) {}

  [[noreturn]] void fail(const std::string& field, const std::string& problem) const {
    throw RowError(file_, row_.line_number, fields_[0], field, problem);
  }
  const std::string& result(Column c) const { return fields_[first_result_ + c]; }
  const std::string& name(Column c) const { return result_columns()[c]; }

  void parameters(const Design* design, std::span<const double> values) const {
    for (std::size_t i = 1; i < first_result_; ++i) {
      const std::string& field = fields_[i];
      const std::string& column = header_[i];
      if (design) {
        const std::string expected = text::number(values[i - 1]);
        if (field != expected) fail(column, field + ", this sweep's design has " + expected);
      } else if (!finite_number(field)) {
        fail(column, quoted(field) + " is not a finite number");
      }
    }
  }

  void results() const {
    const std::string& state = result(status);
    if (state == "ok") {
      finished();
    } else if (state == "failed") {
      failed();
    } else {
      fail(name(status), quoted(state) + " is neither ok nor failed");
    }
    const auto wall = finite_number(result(wall_time));
    if (!wall || *wall < 0.0) fail(name(wall_time), quoted(result(wall_time)) + " is not a finite number >= 0");
  }

 private:
  void number(Column c) const {
    if (!finite_number(result(c))) fail(name(c), quoted(result(c)) + " is not a finite number");
  }

  void finished() const {
    const std::string& word = result(outcome);
    Outcome o = Outcome::undecided;
    for (Outcome known : {Outcome::capture, Outcome::base_collision, Outcome::escape}) {
      if (word == scenario::to_string(known)) o = known;
    }
    if (o == Outcome::undecided) fail(name(outcome), quoted(word) + " is not capture, base_collision or escape (status ok)");
    const auto allowed = reasons_of(o);
    const Reason r = scenario::parse_reason(result(reason_kind));
    if (std::find(allowed.begin(), allowed.end(), r) == allowed.end()) {
      std::string list;
      for (std::size_t i = 0; i < allowed.size(); ++i) {
        list += (i == 0 ? "" : i + 1 == allowed.size() ? " or " : ", ") + std::string(scenario::to_string(allowed[i]));
      }
      fail(name(reason_kind), quoted(result(reason_kind)) + " is not a reason for " + word + " (" + list + ")");
    }
    const bool names_arm = r == Reason::arm_singular || r == Reason::arm_cannot_reach;
    const std::string& a = result(arm);
    if (names_arm ? (a != "1" && a != "2") : a != "0") {
      fail(name(arm), quoted(a) + ": " + result(reason_kind) + (names_arm ? " names arm 1 or 2" : " names no arm (0)"));
    }
    if (o == Outcome::capture) {
      if (result(capture_time) != result(decided_time)) {
        fail(name(capture_time), quoted(result(capture_time)) + ": a capture's capture_time is its decided_time, " +
                                     result(decided_time));
      }
    } else if (!result(capture_time).empty()) {
      fail(name(capture_time), quoted(result(capture_time)) + ": only a capture has one (outcome " + word + ")");
    }
    for (Column c : {decided_time, end_time, final_target_omega, final_base_omega, max_normal_force}) number(c);
    for (Column c : {impacts1, impacts2}) {
      if (!whole_number(result(c))) fail(name(c), quoted(result(c)) + " is not a whole number >= 0");
    }
    if (!result(error).empty()) fail(name(error), quoted(result(error)) + ": a run with status ok has no error");
  }

  void failed() const {
    for (std::size_t c = outcome; c <= max_normal_force; ++c) {
      const auto column = static_cast<Column>(c);
      if (!result(column).empty()) {
        fail(name(column), quoted(result(column)) + " with status failed: a failed run has no result (the field is empty)");
      }
    }
  }

  const std::filesystem::path& file_;
  const std::vector<std::string>& header_;
  const SweepRow& row_;
  std::vector<std::string> fields_;
  std::size_t first_result_;
};

void check_header(const SweepTable& table, const std::filesystem::path& file, const Design* design) {
  const std::vector<std::string> header = text::csv_fields(table.header);
  const auto& results = result_columns();
  if (design) {
    if (table.header != sweep_header(design->parameters())) {
      throw RowError(file, 1, "", "header", "its columns are not this sweep's: " + sweep_header(design->parameters()));
    }
    return;
  }
  const bool layout = header.size() > results.size() && header[0] == "run_id" &&
                      std::equal(results.begin(), results.end(), header.end() - static_cast<std::ptrdiff_t>(results.size()));
  if (!layout) throw RowError(file, 1, "", "header", "not a sweep.csv header (run_id, the parameters, then " + sweep_header({}).substr(7) + ")");
}

}  // namespace

RowError::RowError(const std::filesystem::path& file, std::size_t line, const std::string& run_id, const std::string& field,
                   const std::string& problem)
    : std::invalid_argument(file.string() + ":" + std::to_string(line) + ": " + (run_id.empty() ? "" : "run " + run_id + ": ") +
                         field + ": " + problem),
      field_(field),
      line_(line) {}

void check_rows(const SweepTable& table, const std::filesystem::path& file, const RowCheck& check) {
  check_header(table, file, check.design);
  const std::vector<std::string> header = text::csv_fields(table.header);
  const std::size_t parameters = header.size() - 1 - result_columns().size();
  if (table.dropped_partial_line && !check.rerun_cut_last_row) {
    const auto fields = text::csv_fields(table.partial_line);
    throw RowError(file, table.partial_line_number, fields[0], "row",
                   "cut short (" + std::to_string(fields.size()) + " of " + std::to_string(1 + parameters + result_columns().size()) +
                       " fields, no line break at the end of the file): an interrupted sweep; resume it to rerun that run");
  }
  std::unordered_map<std::size_t, std::size_t> seen;  // run id -> line
  std::vector<double> values(parameters);
  for (const SweepRow& row : table.rows) {
    const RowChecker checker(file, header, row, parameters);
    if (const auto [it, inserted] = seen.emplace(row.id, row.line_number); !inserted) {
      checker.fail("run_id", "also on line " + std::to_string(it->second));
    }
    if (check.design) {
      if (row.id >= check.design->size()) {
        checker.fail("run_id", "not a run of this sweep (" + std::to_string(check.design->size()) + " runs)");
      }
      check.design->values(row.id, values);
    }
    checker.parameters(check.design, values);
    checker.results();
  }
}

}  // namespace dualcap::sweep
