#include "resume_check.hpp"

#include <stdexcept>
#include <string_view>
#include <utility>

#include "dualcap/sweep/row_check.hpp"
#include "dualcap/sweep/sweep_table.hpp"
#include "text.hpp"

namespace dualcap::sweep {
namespace {

// The line that marks a sweep.json as ours.
constexpr std::string_view kManifestFormat = "\"format\": \"dualcap sweep 1\"";

// A SweepDirectoryError in words, with the options named as `names` says.
std::string directory_problem(SweepDirectoryError::Kind kind, const std::filesystem::path& path, const SweepOptionNames& names) {
  const std::string file = path.string();
  const std::string advice = "resume with the same options, or choose another " + std::string(names.out);
  switch (kind) {
    case SweepDirectoryError::Kind::table_exists:
      return file + " exists: " + std::string(names.resume) + " finishes that sweep, or choose another " + std::string(names.out);
    case SweepDirectoryError::Kind::manifest_missing:
      return file + " is missing: without it the rows of sweep.csv cannot be told to belong to this sweep; " + advice;
    case SweepDirectoryError::Kind::manifest_foreign:
      return file + " is not a sweep.json written by dualcap sweep (no " + std::string(kManifestFormat) + "); " + advice;
    case SweepDirectoryError::Kind::manifest_differs:
      return file + " describes another sweep (engine, design, " + std::string(names.set) + " or shard differ): " + advice;
  }
  return file + ": not this sweep's directory";
}

// A resumed sweep's check of OUT/sweep.json: missing, not ours, or another sweep's.
void check_manifest(const std::filesystem::path& file, const std::string& expected) {
  using enum SweepDirectoryError::Kind;
  if (!std::filesystem::exists(file)) throw SweepDirectoryError(manifest_missing, file);
  const std::string content = text::read_file(file);
  if (content.find(kManifestFormat) == std::string::npos) throw SweepDirectoryError(manifest_foreign, file);
  if (content != expected) throw SweepDirectoryError(manifest_differs, file);
}

// Every row as a sweep writes it, with the design's values for its run id, and a run of this
// shard: --resume into a directory of another sweep, or onto an edited row, would otherwise mix
// them into the table as results.
void check_rows_belong(const SweepTable& table, const SweepSettings& s, const std::filesystem::path& file) {
  check_rows(table, file, {.design = s.design.get(), .rerun_cut_last_row = true});
  for (const SweepRow& row : table.rows) {
    if (!s.shard.selects(row.id)) {
      throw std::invalid_argument(file.string() + ":" + std::to_string(row.line_number) + ": run " + std::to_string(row.id) +
                                  ": run_id: not a run of shard " + s.shard.text());
    }
  }
}

}  // namespace

Resumed resume_existing(const SweepSettings& s, const SweepFiles& files) {
  if (!std::filesystem::exists(files.table)) return {};
  if (!s.resume) throw SweepDirectoryError(SweepDirectoryError::Kind::table_exists, files.table);
  check_manifest(files.manifest, files.manifest_text);
  SweepTable table = read_sweep_table(files.table);
  if (table.header != files.header) {
    throw std::invalid_argument(files.table.string() + ": its columns differ from this sweep's");
  }
  check_rows_belong(table, s, files.table);
  Resumed resumed;
  resumed.new_sweep = false;
  for (const SweepRow& row : table.rows) resumed.done.insert(row.id);
  // A row cut by the interruption goes, so that appending starts on a fresh line.
  if (table.dropped_partial_line) write_sorted_table(files.table, files.header, std::move(table.rows));
  return resumed;
}

SweepDirectoryError::SweepDirectoryError(Kind kind, std::filesystem::path file)
    : std::invalid_argument(directory_problem(kind, file, {})), kind_(kind), file_(std::move(file)) {}

std::string describe(const SweepDirectoryError& error, const SweepOptionNames& names) {
  return directory_problem(error.kind(), error.file(), names);
}

}  // namespace dualcap::sweep
