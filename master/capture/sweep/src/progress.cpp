#include "dualcap/sweep/progress.hpp"

#include <unistd.h>

#include <cmath>

namespace dualcap::sweep {

Progress::Progress(std::size_t total, ProgressMode mode, std::FILE* out)
    : total_(total), mode_(mode), out_(out), start_(std::chrono::steady_clock::now()), last_draw_(start_) {
  if (mode_ == ProgressMode::automatic) mode_ = isatty(fileno(out_)) ? ProgressMode::bar : ProgressMode::lines;
}

std::string Progress::duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long s = std::lround(seconds);
  char buffer[32];
  if (s >= 3600) {
    std::snprintf(buffer, sizeof buffer, "%ldh%02ldm", s / 3600, (s % 3600) / 60);
  } else if (s >= 60) {
    std::snprintf(buffer, sizeof buffer, "%ldm%02lds", s / 60, s % 60);
  } else {
    std::snprintf(buffer, sizeof buffer, "%lds", s);
  }
  return buffer;
}

void Progress::advance(bool failed) {
  ++done_;
  if (failed) ++failed_;
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_draw_).count();
  if (mode_ == ProgressMode::bar && (since >= 0.1 || done_ == total_)) {
    draw(false);
  } else if (mode_ == ProgressMode::lines) {
    // A log line every 5 % of the runs but at most every 5 s, and at least every minute.
    const std::size_t step = total_ / 20 > 0 ? total_ / 20 : 1;
    if ((done_ - last_lines_done_ >= step && since >= 5.0) || since >= 60.0) {
      draw(false);
      last_lines_done_ = done_;
    }
  }
}

void Progress::draw(bool final) {
  last_draw_ = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(last_draw_ - start_).count();
  const double fraction = total_ == 0 ? 1.0 : static_cast<double>(done_) / static_cast<double>(total_);
  const double rate = elapsed > 0 ? static_cast<double>(done_) / elapsed : 0.0;
  const double eta = rate > 0 ? static_cast<double>(total_ - done_) / rate : NAN;
  char failed[32] = "";
  if (failed_ > 0) std::snprintf(failed, sizeof failed, ", %zu failed", failed_);
  if (mode_ == ProgressMode::bar) {
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(fraction * kWidth);
    char bar[kWidth + 1];
    for (int i = 0; i < kWidth; ++i) bar[i] = i < filled ? '#' : '.';
    bar[kWidth] = '\0';
    std::fprintf(out_, "\r[%s] %zu/%zu %3.0f%% %.1f runs/s %s %s%s\x1b[K", bar, done_, total_, 100.0 * fraction, rate,
                 final ? "took" : "ETA", final ? duration(elapsed).c_str() : duration(eta).c_str(), failed);
    if (final) std::fputc('\n', out_);
  } else if (mode_ == ProgressMode::lines) {
    if (final) {
      std::fprintf(out_, "sweep: done, %zu runs%s in %s\n", done_, failed, duration(elapsed).c_str());
    } else {
      std::fprintf(out_, "sweep: %zu/%zu runs (%.0f%%)%s, %s elapsed, ETA %s\n", done_, total_, 100.0 * fraction, failed,
                   duration(elapsed).c_str(), duration(eta).c_str());
    }
  }
  std::fflush(out_);
}

void Progress::finish() {
  if (mode_ != ProgressMode::none) draw(true);
}

}  // namespace dualcap::sweep
