// A sweep: every run of a design (or of one shard of it) on worker threads, each with its own
// engine, each finished run appended to OUT/sweep.csv and flushed at once, so an interrupted
// sweep loses only the runs in flight and --resume finishes it. At the end the table is
// rewritten sorted by run id: any number of jobs gives the same file (but for wall_time).
//
// OUT/sweep.json describes the sweep (engine, design, --set values, shard, number of runs);
// --resume refuses a directory whose sweep.json or sweep.csv header differ from this sweep's,
// or a row that is not one this sweep writes (row_check.hpp: this design's values for its run
// id, a known outcome and reason, ...), before it writes anything; a last row cut by an
// interruption is dropped and its run rerun.
#pragma once

#include <cstddef>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <stop_token>
#include <string>
#include <string_view>
#include <vector>

#include "dualcap/sweep/design.hpp"
#include "dualcap/sweep/isolation.hpp"
#include "dualcap/sweep/progress.hpp"
#include "dualcap/sweep/run_engine.hpp"
#include "dualcap/sweep/shard.hpp"
#include "dualcap/sweep/sweep_table.hpp"

namespace dualcap::sweep {

struct SweepSettings {
  std::filesystem::path out_dir = "sweep";
  RunSpec base;                          // every run starts from it (defaults + --set)
  std::vector<std::string> assignments;  // the --set texts, for sweep.json
  std::shared_ptr<const Design> design;
  EngineFactory engine;                  // one engine per worker
  std::string engine_name = "direct";
  unsigned jobs = 0;                     // worker threads; 0: std::thread::hardware_concurrency()
  bool resume = false;                   // skip the run ids already in OUT/sweep.csv
  Shard shard;
  std::optional<std::size_t> max_runs;   // run at most this many in this invocation, then stop
  ProgressMode progress = ProgressMode::automatic;
  // --isolate: each run in a child process (isolation.hpp) instead of a worker's engine; the
  // workers then only wait for their children.
  std::optional<IsolationSettings> isolation;
  // A stop request (SIGINT/SIGTERM, interruption.hpp) ends the sweep early: no new run starts,
  // the runs in flight finish (threads) or are killed and not recorded (--isolate).
  std::stop_token stop;
};

struct SweepReport {
  std::filesystem::path table;   // OUT/sweep.csv
  std::size_t design_runs = 0;   // runs in the design
  std::size_t shard_runs = 0;    // of which this shard selects
  std::size_t already_done = 0;  // found in sweep.csv (--resume)
  std::size_t ran = 0;           // in this invocation
  std::size_t failed = 0;        // of those
  bool complete = false;         // every run of the shard is in sweep.csv
  unsigned jobs = 0;
  bool interrupted = false;      // stopped by a stop request
  double wall_seconds = 0.0;
};

// A directory that cannot take this sweep: a table there already (and not resumed), or, when
// resumed, a sweep.json missing, not ours or another sweep's. The error carries the kind and the
// file; its text names the options in the library's words, and describe() in a front end's
// (the CLI: --resume, --out, --set).
class SweepDirectoryError : public std::invalid_argument {
 public:
  enum class Kind { table_exists, manifest_missing, manifest_foreign, manifest_differs };
  SweepDirectoryError(Kind kind, std::filesystem::path file);
  [[nodiscard]] Kind kind() const noexcept { return kind_; }
  [[nodiscard]] const std::filesystem::path& file() const noexcept { return file_; }

 private:
  Kind kind_;
  std::filesystem::path file_;
};

// How a front end names the options a SweepDirectoryError advises on.
struct SweepOptionNames {
  std::string_view resume = "resuming";  // finishes the sweep in the directory
  std::string_view out = "output directory";
  std::string_view set = "set values";   // the values every run starts from
};

[[nodiscard]] std::string describe(const SweepDirectoryError& error, const SweepOptionNames& names);

// SweepDirectoryError, else std::invalid_argument for bad settings or a directory that does not belong to this sweep;
// std::runtime_error for I/O errors and for an engine that cannot be made. A run that fails is
// not an error: it is recorded as failed and the sweep carries on.
[[nodiscard]] SweepReport run_sweep(const SweepSettings& settings);

// Runs point `id` of the settings' design on `engine`: the row of sweep.csv, failed (with the
// reason) when the engine throws. What a worker thread, and an --isolate child, does per run.
[[nodiscard]] RunRecord run_point(RunEngine& engine, const SweepSettings& settings, std::size_t id);

// sweep.json's content for these settings.
[[nodiscard]] std::string sweep_manifest(const SweepSettings& settings);

}  // namespace dualcap::sweep
