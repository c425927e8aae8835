// Every row of a sweep.csv checked against what format_row() writes, before a reader (merge,
// --resume, the reproduction's report) takes it for a result: a row a person or a tool edited
// would otherwise reach the maps and the report, and the figure scripts, as data.
//
// What a row must be (sweep_table.hpp):
//   - as many fields as the header, the header that of sweep_header() (of the design, if known);
//   - the parameters: finite numbers, and, where the design is known, its values of that run id
//     exactly as written (text::number); a run id at most once, and a run of the design;
//   - status ok: outcome capture | base_collision | escape, with a reason_kind of that outcome
//     (capture: grasp_held, simultaneous_touch; base_collision: base_touched; escape:
//     target_out_of_reach, arm_singular, arm_cannot_reach, end_time), arm 1 or 2 for
//     arm_singular and arm_cannot_reach and 0 otherwise, capture_time equal to decided_time for
//     a capture and empty otherwise, decided_time, end_time and the three final numbers finite,
//     impacts whole numbers >= 0, no error;
//   - status failed: every result column empty (no outcome, reason, times, impacts, numbers),
//     the error in words;
//   - wall_time a finite number >= 0;
//   - the file ends with a line break: a last row without one was cut by an interruption.
#pragma once

#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "dualcap/sweep/design.hpp"
#include "dualcap/sweep/sweep_table.hpp"

namespace dualcap::sweep {

// A row that is not one format_row() writes: "FILE:LINE: run ID: FIELD: why", one line. An
// input refused, like a directory of another sweep (std::invalid_argument).
class RowError : public std::invalid_argument {
 public:
  RowError(const std::filesystem::path& file, std::size_t line, const std::string& run_id, const std::string& field,
           const std::string& problem);
  [[nodiscard]] const std::string& field() const noexcept { return field_; }
  [[nodiscard]] std::size_t line() const noexcept { return line_; }

 private:
  std::string field_;
  std::size_t line_;
};

struct RowCheck {
  const Design* design = nullptr;  // the values of each run id; nullptr: parameters are only checked to be numbers
  // --resume reruns a last row cut by an interruption (its repair); every other reader refuses it.
  bool rerun_cut_last_row = false;
};

// Throws RowError for the first row (or the header) that is not what a sweep writes.
void check_rows(const SweepTable& table, const std::filesystem::path& file, const RowCheck& check = {});

}  // namespace dualcap::sweep
