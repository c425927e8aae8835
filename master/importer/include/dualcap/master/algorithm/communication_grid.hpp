// The communication points of a run: t_n = t0 + n * h from an integer step counter, so that no
// error accumulates over millions of steps; the last point is the stop time exactly.
#pragma once

#include <cstdint>

namespace dualcap::master {

class CommunicationGrid {
 public:
  // Within this fraction of a step, (stop - start) / step counts as an integer.
  static constexpr double kGridTolerance = 1e-6;

  // When (stop - start) / step is not an integer the last step is shorter, which needs
  // `shorter_last_step_allowed` (canHandleVariableCommunicationStepSize); otherwise throws
  // std::invalid_argument. Also throws for non-finite values, step <= 0, stop < start, or more
  // than 1e12 steps.
  CommunicationGrid(double start, double stop, double step, bool shorter_last_step_allowed);

  [[nodiscard]] std::int64_t steps() const noexcept { return steps_; }
  // t_n for n in [0, steps()]; t_steps() == stop.
  [[nodiscard]] double time(std::int64_t n) const noexcept {
    return n >= steps_ ? stop_ : start_ + static_cast<double>(n) * step_;
  }
  [[nodiscard]] double start() const noexcept { return start_; }
  [[nodiscard]] double stop() const noexcept { return stop_; }
  [[nodiscard]] double step() const noexcept { return step_; }
  [[nodiscard]] bool shortened_last_step() const noexcept { return shortened_; }

 private:
  double start_;
  double stop_;
  double step_;
  std::int64_t steps_ = 0;
  bool shortened_ = false;
};

}  // namespace dualcap::master
