#include "dualcap/sweep/sweep_runner.hpp"

#include <chrono>
#include <cmath>
#include <cstddef>
#include <exception>
#include <functional>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <unordered_set>
#include <utility>
#include <vector>

#include "dualcap/master/io/atomic_file.hpp"
#include "dualcap/scenario/run_summary.hpp"
#include "dualcap/sweep/result_mat.hpp"
#include "dualcap/sweep/sweep_table.hpp"
#include "resume_check.hpp"
#include "row_appender.hpp"
#include "text.hpp"
#include "worker_pool.hpp"

namespace dualcap::sweep {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// The first non-finite number of a run's summary, by its sweep.csv column; nullopt if none. A
// run whose values overflowed is recorded as failed, with that column and the time, not as a
// row of inf that the maps and --resume would take for a result.
std::optional<std::string> non_finite_field(const scenario::RunSummary& s) {
  const std::pair<const char*, double> fields[] = {{"decided_time", s.verdict.time},       {"end_time", s.end_time},
                                                   {"final_target_omega", s.final_target_spin},
                                                   {"final_base_omega", s.final_base_spin}, {"max_normal_force", s.max_normal_force}};
  for (const auto& [name, value] : fields) {
    if (!std::isfinite(value)) {
      return std::string(name) + " is " + text::number(value) + " at t = " + text::number(s.end_time) +
             " s: a parameter out of its physical range?";
    }
  }
  return std::nullopt;
}

}  // namespace

RunRecord run_point(RunEngine& engine, const SweepSettings& s, std::size_t id) {
  RunRecord record;
  record.id = id;
  record.values.resize(s.design->parameters().size());
  s.design->values(id, record.values);
  const auto start = Clock::now();
  try {
    const RunSpec spec = run_spec(s.base, *s.design, id);
    record.summary = engine.run(spec);
    if (const auto error = non_finite_field(*record.summary)) {
      record.summary.reset();
      record.error = *error;
    }
  } catch (const std::exception& e) {
    record.error = e.what();
  } catch (...) {
    record.error = "unknown error";
  }
  record.wall_seconds = seconds_since(start);
  return record;
}

std::string sweep_manifest(const SweepSettings& s) {
  std::string j = "{\n";
  j += "  \"format\": \"dualcap sweep 1\",\n";
  j += "  \"engine\": " + scenario::json_quoted(s.engine_name) + ",\n";
  j += "  \"design\": " + scenario::json_quoted(s.design->description()) + ",\n";
  j += "  \"total_runs\": " + std::to_string(s.design->size()) + ",\n";
  j += "  \"shard\": " + scenario::json_quoted(s.shard.text()) + ",\n";
  j += "  \"set\": [";
  for (std::size_t i = 0; i < s.assignments.size(); ++i) j += (i ? ", " : "") + scenario::json_quoted(s.assignments[i]);
  j += "]\n}\n";
  return j;
}

namespace {

SweepFiles sweep_files(const SweepSettings& s) {
  return {s.out_dir / "sweep.csv", s.out_dir / "sweep.json", sweep_header(s.design->parameters()), sweep_manifest(s)};
}

// The shard's run ids not yet done, at most max_runs of them.
std::vector<std::size_t> pending_runs(const SweepSettings& s, const std::unordered_set<std::size_t>& done) {
  std::vector<std::size_t> pending;
  for (std::size_t id = s.shard.index - 1; id < s.design->size(); id += s.shard.count) {
    if (!done.contains(id)) pending.push_back(id);
    if (s.max_runs && pending.size() >= *s.max_runs) break;
  }
  return pending;
}

struct Tally {
  std::size_t ran = 0;
  std::size_t failed = 0;
};

// Runs the pending runs, each row appended to sweep.csv as it finishes (a new sweep's files made
// with its first row); nullopt when a stop came before any run finished: nothing was written.
std::optional<Tally> run_pending(const SweepSettings& s, const SweepFiles& files, bool new_sweep,
                                 std::span<const std::size_t> pending, unsigned jobs, Progress& progress) {
  std::function<void()> create_files;
  if (new_sweep) {
    create_files = [&] {
      // The folder too appears with the first row: a sweep refused by its engine leaves none.
      std::filesystem::create_directories(s.out_dir);
      master::write_file_atomically(files.manifest, files.manifest_text);
      master::write_file_atomically(files.table, files.header + "\n");
    };
  }
  RowAppender appender(files.table, progress, std::move(create_files));
  run_workers(s, pending, jobs, appender, text::csv_fields(files.header).size());
  if (!appender.error().empty()) throw std::runtime_error(appender.error());
  if (appender.ran() == 0 && s.stop.stop_requested()) return std::nullopt;
  appender.make_files();  // a shard without runs still gets its (empty) table
  return Tally{appender.ran(), appender.failed()};
}

}  // namespace

SweepReport run_sweep(const SweepSettings& s) {
  if (!s.design) throw std::invalid_argument("sweep: no design");
  if (!s.engine && !s.isolation) throw std::invalid_argument("sweep: no engine");
  const auto start = Clock::now();
  const SweepFiles files = sweep_files(s);

  SweepReport report;
  report.table = files.table;
  report.design_runs = s.design->size();
  report.shard_runs = s.shard.size_of(s.design->size());
  const Resumed resumed = resume_existing(s, files);
  report.already_done = resumed.done.size();
  const std::vector<std::size_t> pending = pending_runs(s, resumed.done);
  report.jobs = worker_count(s.jobs, pending.size());

  Progress progress(pending.size(), s.progress);
  const auto tally = run_pending(s, files, resumed.new_sweep, pending, report.jobs, progress);
  progress.finish();
  if (!tally) {  // stopped before any run finished: nothing to record, nothing written
    report.interrupted = true;
    report.wall_seconds = seconds_since(start);
    return report;
  }
  report.ran = tally->ran;
  report.failed = tally->failed;
  report.interrupted = s.stop.stop_requested();

  SweepTable table = read_sweep_table(files.table);
  report.complete = table.rows.size() == report.shard_runs;
  // sweep.mat beside sweep.csv, from the same rows (the table is read back whole here anyway).
  write_sweep_mat(files.table.parent_path() / "sweep.mat", files.header, table.rows);
  write_sorted_table(files.table, files.header, std::move(table.rows));
  report.wall_seconds = seconds_since(start);
  return report;
}

}  // namespace dualcap::sweep
