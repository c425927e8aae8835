#include "dualcap/sweep/sweep_runner.hpp"

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <functional>
#include <mutex>
#include <optional>
#include <span>
#include <stdexcept>
#include <string_view>
#include <system_error>
#include <thread>
#include <unordered_set>
#include <utility>

#include "dualcap/master/io/atomic_file.hpp"
#include "dualcap/sweep/result_mat.hpp"
#include "dualcap/sweep/row_check.hpp"
#include "dualcap/sweep/sweep_table.hpp"
#include "dualcap/scenario/run_summary.hpp"
#include "text.hpp"

namespace dualcap::sweep {
namespace {

using Clock = std::chrono::steady_clock;

// The line that marks a sweep.json as ours.
constexpr std::string_view kManifestFormat = "\"format\": \"dualcap sweep 1\"";

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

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

// sweep.csv, appended to row by row by the workers. A new sweep's files (sweep.json and the
// header) are made only when its first run is recorded: a sweep that cannot start (no engine, a
// bad --system) or is stopped before any run finished leaves the directory as it was, so the
// same command, fixed, is not refused for a header-only table.
class TableAppender {
 public:
  // `create_files`: makes sweep.json and the header of a new table (empty for --resume).
  TableAppender(const std::filesystem::path& file, Progress& progress, std::function<void()> create_files)
      : file_name_(file), label_(file.string()), progress_(progress), create_files_(std::move(create_files)) {}
  ~TableAppender() {
    if (file_ != nullptr) std::fclose(file_);
  }
  TableAppender(const TableAppender&) = delete;
  TableAppender& operator=(const TableAppender&) = delete;

  void append(const RunRecord& record) {
    std::string line = format_row(record);
    line += '\n';
    append_line(line, !record.summary);
  }
  // A row formatted elsewhere (an --isolate child), with its line break. Never throws (it runs
  // on the workers): an I/O error is kept for error().
  void append_line(const std::string& line, bool failed) {
    const std::lock_guard lock(mutex_);
    ++ran_;
    if (failed) ++failed_;
    progress_.advance(failed);
    if (!open() || !error_.empty()) return;
    // One write() per row (unbuffered): a signal ends the process before or after a row, never
    // inside one; a full disk may still cut one, which read_sweep_table() then drops.
    if (std::fwrite(line.data(), 1, line.size(), file_) != line.size()) {
      error_ = "cannot write " + label_ + ": " + std::generic_category().message(errno);
    }
  }
  // Makes the files of a new sweep even without a row (a shard without runs); may throw.
  void make_files() {
    const std::lock_guard lock(mutex_);
    if (create_files_) std::exchange(create_files_, nullptr)();
  }
  [[nodiscard]] std::size_t ran() const { return ran_; }
  [[nodiscard]] std::size_t failed() const { return failed_; }
  [[nodiscard]] const std::string& error() const { return error_; }

 private:
  bool open() noexcept {
    if (file_ != nullptr) return true;
    if (!error_.empty()) return false;
    try {
      if (create_files_) std::exchange(create_files_, nullptr)();
    } catch (const std::exception& e) {
      error_ = e.what();
      return false;
    }
    file_ = std::fopen(file_name_.c_str(), "ae");  // e: not inherited by --isolate children
    if (file_ == nullptr) {
      error_ = "cannot open " + label_ + ": " + std::generic_category().message(errno);
      return false;
    }
    // Unbuffered: each row goes out in one write(), which a signal cannot cut in half.
    std::setvbuf(file_, nullptr, _IONBF, 0);
    return true;
  }

  std::filesystem::path file_name_;
  std::FILE* file_ = nullptr;
  std::string label_;
  Progress& progress_;
  std::function<void()> create_files_;
  std::mutex mutex_;
  std::size_t ran_ = 0;
  std::size_t failed_ = 0;
  std::string error_;
};

// The status column of a row (third from the end: status, error, wall_time).
bool row_failed(const std::string& line) {
  std::string_view row = line;
  if (!row.empty() && row.back() == '\n') row.remove_suffix(1);
  const auto fields = text::csv_fields(row);
  return fields.size() < 3 || fields[fields.size() - 3] != "ok";
}

RunRecord failed_record(const SweepSettings& s, std::size_t id, std::string error, double wall_seconds) {
  RunRecord record;
  record.id = id;
  record.values.resize(s.design->parameters().size());
  s.design->values(id, record.values);
  record.error = std::move(error);
  record.wall_seconds = wall_seconds;
  return record;
}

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

// Where a sweep's files are, and what they must hold.
struct SweepFiles {
  std::filesystem::path table;     // OUT/sweep.csv
  std::filesystem::path manifest;  // OUT/sweep.json
  std::string header;              // sweep.csv's first line
  std::string manifest_text;       // sweep.json's content
};

SweepFiles sweep_files(const SweepSettings& s) {
  return {s.out_dir / "sweep.csv", s.out_dir / "sweep.json", sweep_header(s.design->parameters()), sweep_manifest(s)};
}

// What a sweep finds in its directory: the runs already done, and whether its files are this
// invocation's to make (a new sweep) or are there (a resumed one).
struct Resumed {
  std::unordered_set<std::size_t> done;
  bool new_sweep = true;
};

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

// The shard's run ids not yet done, at most max_runs of them.
std::vector<std::size_t> pending_runs(const SweepSettings& s, const std::unordered_set<std::size_t>& done) {
  std::vector<std::size_t> pending;
  for (std::size_t id = s.shard.index - 1; id < s.design->size(); id += s.shard.count) {
    if (!done.contains(id)) pending.push_back(id);
    if (s.max_runs && pending.size() >= *s.max_runs) break;
  }
  return pending;
}

// The jobs asked for (0: every core), no more than there are runs, at least one.
unsigned worker_count(unsigned requested, std::size_t runs) {
  unsigned jobs = requested != 0 ? requested : std::max(1u, std::thread::hardware_concurrency());
  if (runs < jobs) jobs = static_cast<unsigned>(std::max<std::size_t>(1, runs));
  return jobs;
}

// The pending runs, handed out one at a time to the workers; the first error that ends the
// sweep (an engine that cannot be made, an --isolate child that cannot start) stops them all.
class WorkQueue {
 public:
  WorkQueue(std::span<const std::size_t> pending, std::stop_token stop) : pending_(pending), stop_(std::move(stop)) {}

  // The next run id; nullopt when all are taken, the sweep failed or a stop was requested.
  std::optional<std::size_t> next() {
    if (abort_ || stop_.stop_requested()) return std::nullopt;
    const std::size_t i = next_++;
    if (i >= pending_.size()) return std::nullopt;
    return pending_[i];
  }
  void fail(std::exception_ptr error) {
    const std::lock_guard lock(mutex_);
    if (!error_) error_ = std::move(error);
    abort_ = true;
  }
  void rethrow_failure() const {
    if (error_) std::rethrow_exception(error_);
  }

 private:
  std::span<const std::size_t> pending_;
  std::stop_token stop_;
  std::atomic<std::size_t> next_{0};
  std::atomic<bool> abort_{false};
  std::mutex mutex_;
  std::exception_ptr error_;
};

void engine_worker(const SweepSettings& s, WorkQueue& queue, TableAppender& appender) {
  std::unique_ptr<RunEngine> engine;
  try {
    engine = s.engine();  // each worker its own engine (and FMU instances)
  } catch (...) {
    queue.fail(std::current_exception());
    return;
  }
  while (const auto id = queue.next()) appender.append(run_point(*engine, s, *id));
}

// `fields`: the columns of a row, which a child's row must have.
void isolated_worker(const SweepSettings& s, WorkQueue& queue, TableAppender& appender, std::size_t fields) {
  while (const auto id = queue.next()) {
    const auto run_start = Clock::now();
    ChildOutcome child;
    try {
      child = run_in_child(*s.isolation, *id, fields, s.stop);
    } catch (...) {
      queue.fail(std::current_exception());
      return;
    }
    switch (child.kind) {
      case ChildOutcome::Kind::row: appender.append_line(child.text, row_failed(child.text)); break;
      case ChildOutcome::Kind::crashed:
        appender.append(failed_record(s, *id, child.text, seconds_since(run_start)));
        break;
      case ChildOutcome::Kind::setup_error:
        queue.fail(std::make_exception_ptr(std::runtime_error(child.text)));
        return;
      case ChildOutcome::Kind::interrupted: return;
    }
  }
}

// Runs `pending` on `jobs` workers; rethrows the error that ended the sweep, if any.
void run_workers(const SweepSettings& s, std::span<const std::size_t> pending, unsigned jobs, TableAppender& appender,
                 std::size_t fields) {
  WorkQueue queue(pending, s.stop);
  {
    std::vector<std::jthread> workers;
    for (unsigned w = 0; w < jobs && !pending.empty(); ++w) {
      if (s.isolation) {
        workers.emplace_back([&] { isolated_worker(s, queue, appender, fields); });
      } else {
        workers.emplace_back([&] { engine_worker(s, queue, appender); });
      }
    }
  }  // the jthreads join here
  queue.rethrow_failure();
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
  TableAppender appender(files.table, progress, std::move(create_files));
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

SweepDirectoryError::SweepDirectoryError(Kind kind, std::filesystem::path file)
    : std::invalid_argument(directory_problem(kind, file, {})), kind_(kind), file_(std::move(file)) {}

std::string describe(const SweepDirectoryError& error, const SweepOptionNames& names) {
  return directory_problem(error.kind(), error.file(), names);
}

}  // namespace dualcap::sweep
