// Progress of a sweep on stderr: a bar with the rate and ETA redrawn in place on a terminal,
// plain lines (every 5 % of the runs, at most every 5 s and at least every minute) when stderr is a file or a pipe (batch jobs' logs).
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdio>
#include <string>

namespace dualcap::sweep {

enum class ProgressMode { automatic, bar, lines, none };

class Progress {
 public:
  // total: runs this invocation has to do; automatic picks bar on a TTY, else lines.
  Progress(std::size_t total, ProgressMode mode, std::FILE* out = stderr);
  // One run finished. Not thread-safe: the caller serialises.
  void advance(bool failed);
  // The final line (and the bar's line break).
  void finish();

  // "1h02m", "3m05s", "12s" (for the ETA and tests).
  [[nodiscard]] static std::string duration(double seconds);

 private:
  void draw(bool final);

  std::size_t total_ = 0;
  std::size_t done_ = 0;
  std::size_t failed_ = 0;
  ProgressMode mode_ = ProgressMode::none;
  std::FILE* out_ = nullptr;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
  std::size_t last_lines_done_ = 0;
};

}  // namespace dualcap::sweep
