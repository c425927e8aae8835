#include "worker_pool.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <stop_token>
#include <string>
#include <string_view>
#include <thread>
#include <utility>
#include <vector>

#include "dualcap/sweep/isolation.hpp"
#include "dualcap/sweep/sweep_table.hpp"
#include "text.hpp"

namespace dualcap::sweep {
namespace {

using Clock = std::chrono::steady_clock;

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

void engine_worker(const SweepSettings& s, WorkQueue& queue, RowAppender& appender) {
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
void isolated_worker(const SweepSettings& s, WorkQueue& queue, RowAppender& appender, std::size_t fields) {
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
      case ChildOutcome::Kind::crashed: {
        const double wall_seconds = std::chrono::duration<double>(Clock::now() - run_start).count();
        appender.append(failed_record(s, *id, child.text, wall_seconds));
        break;
      }
      case ChildOutcome::Kind::setup_error:
        queue.fail(std::make_exception_ptr(std::runtime_error(child.text)));
        return;
      case ChildOutcome::Kind::interrupted: return;
    }
  }
}

}  // namespace

unsigned worker_count(unsigned requested, std::size_t runs) {
  unsigned jobs = requested != 0 ? requested : std::max(1u, std::thread::hardware_concurrency());
  if (runs < jobs) jobs = static_cast<unsigned>(std::max<std::size_t>(1, runs));
  return jobs;
}

void run_workers(const SweepSettings& s, std::span<const std::size_t> pending, unsigned jobs, RowAppender& appender,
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

}  // namespace dualcap::sweep
