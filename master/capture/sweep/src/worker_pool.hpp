// The worker threads of a sweep: each takes the next pending run, runs it on its own engine (or,
// with --isolate, waits for the child process that runs it) and appends its row. Private to the
// sweep library (sweep_runner.cpp).
#pragma once

#include <cstddef>
#include <span>

#include "dualcap/sweep/sweep_runner.hpp"
#include "row_appender.hpp"

namespace dualcap::sweep {

// The jobs asked for (0: every core), no more than there are runs, at least one.
[[nodiscard]] unsigned worker_count(unsigned requested, std::size_t runs);

// Runs `pending` on `jobs` workers, each row appended to `appender` as its run finishes;
// `fields`: the columns of a row, which an --isolate child's row must have. A stop request ends
// the handing out of runs; the first error that ends the sweep (an engine that cannot be made, an
// --isolate child that cannot start) stops every worker and is rethrown here.
void run_workers(const SweepSettings& s, std::span<const std::size_t> pending, unsigned jobs, RowAppender& appender,
                 std::size_t fields);

}  // namespace dualcap::sweep
