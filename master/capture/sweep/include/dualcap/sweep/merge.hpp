// dualcap merge: the sweep.csv files of the shards of one sweep combined into one table sorted
// by run id, the same file the sweep gives on one machine (but for wall_time).
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace dualcap::sweep {

struct MergeReport {
  std::size_t rows = 0;
  std::size_t expected_runs = 0;
  std::vector<std::string> notes;  // what could not be checked
};

// Refuses (std::invalid_argument, naming the files and ids) shards whose headers differ, whose
// sweep.json (when beside them) describe different sweeps, a row that is not one the sweep
// writes (RowError, row_check.hpp: its parameters against sweep.json's design, or only as
// numbers without one, with a note), a run id in two shards, ids missing from 0 .. N-1 and
// ids >= N. Nothing is written before every shard has been read and checked. N is expected_runs if given, else sweep.json's total_runs, else
// the largest id + 1 (with a note). Writes `out` sorted, and a sweep.json beside it when the
// shards had one (shard "1/1": the directory then reads as the sweep run on one machine).
MergeReport merge_tables(const std::filesystem::path& out, std::span<const std::filesystem::path> shards,
                         std::optional<std::size_t> expected_runs = std::nullopt);

}  // namespace dualcap::sweep
