// A sweep's directory before it runs: its files, and for --resume the check that what is there
// is this sweep's (sweep.json, the header of sweep.csv, every row) before anything is written, so
// that the rows of another sweep, or an edited row, never mix into the table as results.
// Private to the sweep library (sweep_runner.cpp).
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <unordered_set>

#include "dualcap/sweep/sweep_runner.hpp"

namespace dualcap::sweep {

// Where a sweep's files are, and what they must hold.
struct SweepFiles {
  std::filesystem::path table;     // OUT/sweep.csv
  std::filesystem::path manifest;  // OUT/sweep.json
  std::string header;              // sweep.csv's first line
  std::string manifest_text;       // sweep.json's content
};

// What a sweep finds in its directory: the runs already done, and whether its files are this
// invocation's to make (a new sweep) or are there (a resumed one).
struct Resumed {
  std::unordered_set<std::size_t> done;
  bool new_sweep = true;
};

// Nothing done when there is no table yet. A table there: SweepDirectoryError unless resumed, or
// when sweep.json is missing, not ours or another sweep's; std::invalid_argument for a header or
// a row that is not this sweep's. A last row cut by an interruption is dropped from the file, so
// that appending starts on a fresh line and that run runs again.
[[nodiscard]] Resumed resume_existing(const SweepSettings& s, const SweepFiles& files);

}  // namespace dualcap::sweep
