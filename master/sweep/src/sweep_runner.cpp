#include "dualcap/sweep/sweep_runner.hpp"

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <optional>
#include <utility>
#include <cstdio>
#include <exception>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <system_error>
#include <thread>
#include <unordered_set>

#include "dualcap/master/io/atomic_file.hpp"
#include "dualcap/sweep/sweep_table.hpp"
#include "dualcap/scenario/run_summary.hpp"
#include "text.hpp"

namespace dualcap::sweep {
namespace {

using Clock = std::chrono::steady_clock;

// --resume's check of OUT/sweep.json: missing, not ours, or another sweep's, each said as such.
void check_manifest(const std::filesystem::path& file, const std::string& expected) {
  const auto advice = "resume with the same options, or choose another --out";
  if (!std::filesystem::exists(file)) {
    throw std::invalid_argument(file.string() + " is missing: without it the rows of sweep.csv cannot be told to belong to this " +
                                "sweep; " + advice);
  }
  const std::string content = text::read_file(file);
  if (content.find("\"format\": \"dualcap sweep 1\"") == std::string::npos) {
    throw std::invalid_argument(file.string() + " is not a sweep.json written by dualcap sweep (no \"format\": \"dualcap sweep 1\"); " +
                                advice);
  }
  if (content != expected) {
    throw std::invalid_argument(file.string() + " describes another sweep (engine, design, --set or shard differ): " + advice);
  }
}

// The run ids the design gives the rows found, checked value by value: --resume into a
// directory of another sweep would otherwise mix two sweeps in one table.
void check_rows_belong(const SweepTable& table, const SweepSettings& s, const std::filesystem::path& file) {
  const Design& design = *s.design;
  std::vector<double> values(design.parameters().size());
  std::unordered_set<std::size_t> seen;
  for (const SweepRow& row : table.rows) {
    const auto where = [&] { return file.string() + ": run " + std::to_string(row.id) + ": "; };
    if (row.id >= design.size() || !s.shard.selects(row.id)) {
      throw std::invalid_argument(where() + "not a run of this sweep (" + std::to_string(design.size()) + " runs, shard " +
                                  s.shard.text() + ")");
    }
    if (!seen.insert(row.id).second) throw std::invalid_argument(where() + "appears twice");
    design.values(row.id, values);
    const auto fields = text::csv_fields(row.line);
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (fields[i + 1] != text::number(values[i])) {
        throw std::invalid_argument(where() + design.parameters()[i]->name + " = " + fields[i + 1] + ", this sweep has " +
                                    text::number(values[i]));
      }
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
  record.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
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

SweepReport run_sweep(const SweepSettings& s) {
  if (!s.design) throw std::invalid_argument("sweep: no design");
  if (!s.engine && !s.isolation) throw std::invalid_argument("sweep: no engine");
  const auto start = Clock::now();
  std::filesystem::create_directories(s.out_dir);
  const std::filesystem::path table_file = s.out_dir / "sweep.csv";
  const std::filesystem::path manifest_file = s.out_dir / "sweep.json";
  const std::string header = sweep_header(s.design->parameters());
  const std::string manifest = sweep_manifest(s);

  SweepReport report;
  report.table = table_file;
  report.design_runs = s.design->size();
  report.shard_runs = s.shard.size_of(s.design->size());

  std::unordered_set<std::size_t> done;
  bool created_here = false;  // a new sweep: sweep.csv and sweep.json are this invocation's to make
  if (std::filesystem::exists(table_file)) {
    if (!s.resume) {
      throw std::invalid_argument(table_file.string() + " exists: --resume finishes that sweep, or choose another --out");
    }
    check_manifest(manifest_file, manifest);
    SweepTable table = read_sweep_table(table_file);
    if (table.header != header) {
      throw std::invalid_argument(table_file.string() + ": its columns differ from this sweep's");
    }
    check_rows_belong(table, s, table_file);
    for (const SweepRow& row : table.rows) done.insert(row.id);
    // A row cut by the interruption goes, so that appending starts on a fresh line.
    if (table.dropped_partial_line) write_sorted_table(table_file, header, std::move(table.rows));
  } else {
    created_here = true;
  }
  report.already_done = done.size();

  std::vector<std::size_t> pending;
  for (std::size_t id = s.shard.index - 1; id < s.design->size(); id += s.shard.count) {
    if (!done.contains(id)) pending.push_back(id);
    if (s.max_runs && pending.size() >= *s.max_runs) break;
  }

  unsigned jobs = s.jobs != 0 ? s.jobs : std::max(1u, std::thread::hardware_concurrency());
  if (pending.size() < jobs) jobs = static_cast<unsigned>(std::max<std::size_t>(1, pending.size()));
  report.jobs = jobs;

  Progress progress(pending.size(), s.progress);
  {
    std::function<void()> create_files;
    if (created_here) {
      create_files = [&] {
        master::write_file_atomically(manifest_file, manifest);
        master::write_file_atomically(table_file, header + "\n");
      };
    }
    TableAppender appender(table_file, progress, std::move(create_files));
    std::atomic<std::size_t> next{0};
    std::atomic<bool> abort{false};
    std::mutex error_mutex;
    std::exception_ptr engine_error;
    {
      const auto fail_sweep = [&](std::exception_ptr error) {
        const std::lock_guard lock(error_mutex);
        if (!engine_error) engine_error = std::move(error);
        abort = true;
      };
      const auto engine_worker = [&] {
        std::unique_ptr<RunEngine> engine;
        try {
          engine = s.engine();  // each worker its own engine (and FMU instances)
        } catch (...) {
          fail_sweep(std::current_exception());
          return;
        }
        while (!abort && !s.stop.stop_requested()) {
          const std::size_t i = next++;
          if (i >= pending.size()) break;
          appender.append(run_point(*engine, s, pending[i]));
        }
      };
      const std::size_t fields = text::csv_fields(header).size();
      const auto isolated_worker = [&] {
        while (!abort && !s.stop.stop_requested()) {
          const std::size_t i = next++;
          if (i >= pending.size()) break;
          const auto run_start = Clock::now();
          ChildOutcome child;
          try {
            child = run_in_child(*s.isolation, pending[i], fields, s.stop);
          } catch (...) {
            fail_sweep(std::current_exception());
            return;
          }
          const double wall = std::chrono::duration<double>(Clock::now() - run_start).count();
          switch (child.kind) {
            case ChildOutcome::Kind::row: appender.append_line(child.text, row_failed(child.text)); break;
            case ChildOutcome::Kind::crashed: appender.append(failed_record(s, pending[i], child.text, wall)); break;
            case ChildOutcome::Kind::setup_error:
              fail_sweep(std::make_exception_ptr(std::runtime_error(child.text)));
              return;
            case ChildOutcome::Kind::interrupted: return;
          }
        }
      };
      // Declared after everything the workers use, so that it joins them before those go.
      std::vector<std::jthread> workers;
      for (unsigned w = 0; w < jobs && !pending.empty(); ++w) {
        if (s.isolation) {
          workers.emplace_back(isolated_worker);
        } else {
          workers.emplace_back(engine_worker);
        }
      }
    }  // the jthreads join here
    if (engine_error) std::rethrow_exception(engine_error);
    if (!appender.error().empty()) throw std::runtime_error(appender.error());
    // Stopped before any run finished: nothing to record, nothing written.
    if (appender.ran() == 0 && s.stop.stop_requested()) {
      progress.finish();
      report.interrupted = true;
      report.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
      return report;
    }
    appender.make_files();  // a shard without runs still gets its (empty) table
    report.ran = appender.ran();
    report.failed = appender.failed();
  }
  progress.finish();
  report.interrupted = s.stop.stop_requested();

  SweepTable table = read_sweep_table(table_file);
  report.complete = table.rows.size() == report.shard_runs;
  write_sorted_table(table_file, header, std::move(table.rows));
  report.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return report;
}

}  // namespace dualcap::sweep
