// sweep.csv: one row per run, in the order runs finish while a sweep runs (each row flushed as
// it is written), sorted by run id when the sweep ends. Columns:
//   run_id, <one per design parameter>, outcome, reason_kind, arm, reason, capture_time,
//   decided_time, end_time, impacts1, impacts2, final_target_omega, final_base_omega,
//   max_normal_force, status, error, wall_time
// outcome is capture | base_collision | escape (empty for a failed run), capture_time is empty
// unless captured, status is ok | failed with the error in words; reason and error are quoted.
// wall_time (s) is last: it is the only column that differs between two runs of one sweep.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "dualcap/scenario/run_summary.hpp"
#include "dualcap/sweep/parameter_table.hpp"

namespace dualcap::sweep {

[[nodiscard]] std::string sweep_header(std::span<const Parameter* const> parameters);

struct RunRecord {
  std::size_t id = 0;
  std::vector<double> values;                  // the design's values of this run
  std::optional<scenario::RunSummary> summary;  // empty: the run failed
  std::string error;
  double wall_seconds = 0.0;
};

// One line of sweep.csv, without the line break.
[[nodiscard]] std::string format_row(const RunRecord& record);

struct SweepRow {
  std::size_t id = 0;
  std::string line;          // as in the file
  std::size_t line_number = 0;  // in the file (the header is line 1); 0 for a row made in code
};

struct SweepTable {
  std::string header;
  std::vector<SweepRow> rows;
  bool dropped_partial_line = false;  // the file ended inside a row (an interrupted write)
  std::size_t partial_line_number = 0;  // that row's line
  std::string partial_line;             // and its text
};

// Reads a sweep.csv: the header and every complete row; a last line without '\n' is a row cut
// by an interruption and is set aside (partial_line), for the reader to refuse or rerun
// (row_check.hpp). std::runtime_error naming the file, line and run id for a row whose run id
// is not a number or whose field count differs from the header's.
[[nodiscard]] SweepTable read_sweep_table(const std::filesystem::path& file);

// The fields of one sweep.csv line (the header or a row), quotes removed.
[[nodiscard]] std::vector<std::string> split_fields(std::string_view line);

// Writes header + rows sorted by id to `file` through a temporary file and a rename.
void write_sorted_table(const std::filesystem::path& file, const std::string& header, std::vector<SweepRow> rows);

}  // namespace dualcap::sweep
