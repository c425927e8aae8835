#include "dualcap/sweep/merge.hpp"

#include <map>
#include <memory>
#include <regex>
#include <stdexcept>
#include <string_view>

#include "dualcap/master/io/atomic_file.hpp"
#include "dualcap/sweep/design_text.hpp"
#include "dualcap/sweep/row_check.hpp"
#include "dualcap/sweep/sweep_table.hpp"
#include "text.hpp"

namespace dualcap::sweep {
namespace {

struct Manifest {
  std::filesystem::path file;
  std::string without_shard;  // the text with the shard line blanked, to compare sweeps
  std::size_t total_runs = 0;
  std::shared_ptr<const Design> design;  // read back from its "design" line
};

// A JSON string's content (scenario::json_quoted's escapes of " and \ undone; a design's text has
// no control characters).
std::string json_unquoted(std::string_view quoted) {
  std::string text;
  for (std::size_t i = 0; i < quoted.size(); ++i) {
    if (quoted[i] == '\\' && i + 1 < quoted.size()) ++i;
    text += quoted[i];
  }
  return text;
}

const std::regex& shard_line() {
  static const std::regex pattern(R"re("shard": "[0-9]+/[0-9]+")re");
  return pattern;
}

std::optional<Manifest> read_manifest(const std::filesystem::path& table) {
  const std::filesystem::path file = table.parent_path() / "sweep.json";
  if (!std::filesystem::exists(file)) return std::nullopt;
  Manifest m;
  m.file = file;
  const std::string content = text::read_file(file);
  m.without_shard = std::regex_replace(content, shard_line(), "\"shard\": \"1/1\"");
  std::smatch match;
  static const std::regex total(R"re("total_runs": ([0-9]+))re");
  if (!std::regex_search(content, match, total)) throw std::invalid_argument(file.string() + ": no total_runs");
  m.total_runs = std::stoull(match[1].str());
  static const std::regex design(R"re("design": "((?:[^"\\]|\\.)*)")re");
  if (!std::regex_search(content, match, design)) throw std::invalid_argument(file.string() + ": no design");
  try {
    m.design = design_from_description(json_unquoted(match[1].str()));
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(file.string() + ": " + e.what());
  }
  return m;
}

}  // namespace

MergeReport merge_tables(const std::filesystem::path& out, std::span<const std::filesystem::path> shards,
                         std::optional<std::size_t> expected_runs) {
  if (shards.empty()) throw std::invalid_argument("merge: no shard tables");
  // merge reads its shards and never writes them: OUT may not be one, and the sweep.json
  // written beside OUT may not be a shard's (shard K/N would become 1/1, and --resume on that
  // shard refused).
  const std::filesystem::path out_manifest = std::filesystem::absolute(out).parent_path() / "sweep.json";
  for (const auto& shard : shards) {
    if (master::same_file(out, shard)) {
      throw std::invalid_argument("OUT " + out.string() + " is the shard " + shard.string() +
                                  ": merge never rewrites its inputs; choose another OUT");
    }
    const auto shard_manifest = shard.parent_path() / "sweep.json";
    if (std::filesystem::exists(shard_manifest) && master::same_file(out_manifest, shard_manifest)) {
      throw std::invalid_argument("OUT " + out.string() + " is in the folder of the shard " + shard.string() +
                                  ", whose sweep.json merge would replace: write OUT into another folder");
    }
  }
  MergeReport report;
  std::string header;
  std::vector<SweepRow> rows;
  std::map<std::size_t, std::size_t> owner;  // run id -> shard index
  std::optional<Manifest> first_manifest;
  std::size_t without_manifest = 0;
  std::vector<SweepTable> tables;
  for (std::size_t f = 0; f < shards.size(); ++f) {
    const std::filesystem::path& file = shards[f];
    SweepTable& table = tables.emplace_back(read_sweep_table(file));
    if (f == 0) {
      header = table.header;
    } else if (table.header != header) {
      throw std::invalid_argument(file.string() + ": its columns differ from " + shards[0].string() + "'s");
    }
    if (const auto m = read_manifest(file)) {
      if (!first_manifest) {
        first_manifest = m;
      } else if (m->without_shard != first_manifest->without_shard) {
        throw std::invalid_argument(m->file.string() + " and " + first_manifest->file.string() + " describe different sweeps");
      }
    } else {
      ++without_manifest;
    }
  }
  // Every row as a sweep writes it, its parameters those sweep.json's design gives its run id.
  for (std::size_t f = 0; f < shards.size(); ++f) {
    check_rows(tables[f], shards[f], {.design = first_manifest ? first_manifest->design.get() : nullptr});
  }
  for (std::size_t f = 0; f < shards.size(); ++f) {
    const std::filesystem::path& file = shards[f];
    for (SweepRow& row : tables[f].rows) {
      const auto [it, inserted] = owner.emplace(row.id, f);
      if (!inserted) {
        throw std::invalid_argument("run id " + std::to_string(row.id) + " is in both " + shards[it->second].string() + " and " +
                                    file.string());
      }
      rows.push_back(std::move(row));
    }
  }

  if (expected_runs) {
    report.expected_runs = *expected_runs;
  } else if (first_manifest) {
    report.expected_runs = first_manifest->total_runs;
    if (without_manifest > 0) report.notes.push_back(std::to_string(without_manifest) + " shard(s) without a sweep.json beside them");
  } else {
    report.expected_runs = owner.empty() ? 0 : owner.rbegin()->first + 1;
    report.notes.push_back("no sweep.json beside the shards and no --expect: ids checked up to the largest found only");
  }
  if (!first_manifest) report.notes.push_back("no sweep.json beside the shards: parameter columns checked to be numbers, not against the design");
  if (!owner.empty() && owner.rbegin()->first >= report.expected_runs) {
    throw std::invalid_argument("run id " + std::to_string(owner.rbegin()->first) + " is beyond the sweep's " +
                                std::to_string(report.expected_runs) + " runs");
  }
  if (owner.size() != report.expected_runs) {
    std::string missing;
    std::size_t count = 0;
    for (std::size_t id = 0; id < report.expected_runs; ++id) {
      if (owner.contains(id)) continue;
      if (++count <= 10) missing += (missing.empty() ? "" : ", ") + std::to_string(id);
    }
    if (count > 10) missing += ", ...";
    throw std::invalid_argument(std::to_string(count) + " of " + std::to_string(report.expected_runs) +
                                " runs missing from the shards: " + missing);
  }

  if (!out.parent_path().empty()) std::filesystem::create_directories(out.parent_path());
  report.rows = rows.size();
  write_sorted_table(out, header, std::move(rows));
  if (first_manifest) master::write_file_atomically(out_manifest, first_manifest->without_shard);
  return report;
}

}  // namespace dualcap::sweep
