#include "dualcap/sweep/sweep_table.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <stdexcept>
#include <system_error>

#include "dualcap/master/io/atomic_file.hpp"
#include "dualcap/master/io/text_out.hpp"
#include "text.hpp"

namespace dualcap::sweep {

std::string sweep_header(std::span<const Parameter* const> parameters) {
  std::string header = "run_id";
  for (const Parameter* p : parameters) {
    header += ',';
    header += p->name;
  }
  header +=
      ",outcome,reason_kind,arm,reason,capture_time,decided_time,end_time,impacts1,impacts2,final_target_omega,"
      "final_base_omega,max_normal_force,status,error,wall_time";
  return header;
}

std::vector<std::string> split_fields(std::string_view line) { return text::csv_fields(line); }

std::string format_row(const RunRecord& r) {
  std::string line = std::to_string(r.id);
  // Appended field by field (GCC 12 warns falsely on "," + std::string at -O2: PR 105329).
  const auto field = [&line](std::string_view text) {
    line += ',';
    line += text;
  };
  for (double v : r.values) field(text::number(v));
  if (r.summary) {
    const scenario::RunSummary& s = *r.summary;
    const bool captured = s.verdict.outcome == scenario::Outcome::capture;
    field(scenario::to_string(s.verdict.outcome));
    field(scenario::to_string(s.verdict.reason_kind));
    field(std::to_string(s.verdict.arm));
    field(text::csv_quoted(s.verdict.reason));
    field(captured ? text::number(s.verdict.time) : std::string());
    field(text::number(s.verdict.time));
    field(text::number(s.end_time));
    field(std::to_string(s.impacts[0]));
    field(std::to_string(s.impacts[1]));
    field(text::number(s.final_target_spin));
    field(text::number(s.final_base_spin));
    field(text::number(s.max_normal_force));
    field("ok");
    field("\"\"");
  } else {
    field("");                    // outcome
    field("");                    // reason_kind
    field("");                    // arm
    field("\"\"");                // reason
    for (int i = 0; i < 8; ++i) field("");  // capture_time .. max_normal_force
    field("failed");
    field(text::csv_quoted(r.error));
  }
  char wall[32];
  std::snprintf(wall, sizeof wall, "%.4f", r.wall_seconds);
  field(wall);
  return line;
}

SweepTable read_sweep_table(const std::filesystem::path& file) {
  const std::string content = text::read_file(file);
  SweepTable table;
  const auto lines = text::lines(content);
  if (lines.empty()) throw std::runtime_error(file.string() + ": empty, no header");
  if (content.back() != '\n') {
    if (lines.size() == 1) throw std::runtime_error(file.string() + ": the header line is incomplete");
    table.dropped_partial_line = true;
  }
  const std::size_t complete = lines.size() - (table.dropped_partial_line ? 1 : 0);
  if (table.dropped_partial_line) {
    table.partial_line_number = lines.size();
    table.partial_line = std::string(lines.back());
  }
  table.header = std::string(lines[0]);
  const std::size_t columns = text::csv_fields(table.header).size();
  for (std::size_t i = 1; i < complete; ++i) {
    const std::string_view line = lines[i];
    if (line.empty()) continue;
    const auto where = [&] { return file.string() + ":" + std::to_string(i + 1) + ": "; };
    const auto fields = text::csv_fields(line);
    if (fields.size() != columns) {
      throw std::runtime_error(where() + "run " + fields[0] + ": " + std::to_string(fields.size()) + " fields, the header has " +
                               std::to_string(columns) + " (a cut or edited row)");
    }
    SweepRow row;
    const std::string& id = fields[0];
    const auto [ptr, error] = std::from_chars(id.data(), id.data() + id.size(), row.id);
    if (id.empty() || error != std::errc() || ptr != id.data() + id.size()) {
      throw std::runtime_error(where() + "run id \"" + id + "\" is not a number");
    }
    row.line = std::string(line);
    row.line_number = i + 1;
    table.rows.push_back(std::move(row));
  }
  return table;
}

void write_sorted_table(const std::filesystem::path& file, const std::string& header, std::vector<SweepRow> rows) {
  std::stable_sort(rows.begin(), rows.end(), [](const SweepRow& a, const SweepRow& b) { return a.id < b.id; });
  // Atomic: a reader (and a signal) sees the old or the new table, never half of one.
  master::AtomicFile out(file);
  master::TextOut text(out);
  text.put(header);
  text.end_row();
  for (const SweepRow& row : rows) {
    text.put(row.line);
    text.end_row();
  }
  text.flush();
  out.commit();
}

}  // namespace dualcap::sweep
