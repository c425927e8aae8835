// A communication step cut into equal sub-steps of at most `fine` seconds: the refinement while a
// hand is in contact, in the system (StepRefinement) and in the in-process engine alike. The
// points are computed from the step's start, so they do not drift, and the last one is the end of
// the step exactly.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "dualcap/master/algorithm/communication_grid.hpp"

namespace dualcap::master {

class SubSteps {
 public:
  // `fine` > 0; a step of at most `fine` (to the grid's tolerance) is one sub-step.
  SubSteps(double time, double step_size, double fine) noexcept
      : time_(time),
        step_size_(step_size),
        count_(static_cast<std::int64_t>(std::max(1.0, std::ceil(step_size / fine - CommunicationGrid::kGridTolerance)))) {}

  [[nodiscard]] std::int64_t count() const noexcept { return count_; }
  // The k-th point, k in [0, count()]: point(0) is the start, point(count()) the end.
  [[nodiscard]] double point(std::int64_t k) const noexcept {
    if (k == 0) return time_;
    if (k == count_) return time_ + step_size_;
    return time_ + step_size_ * static_cast<double>(k) / static_cast<double>(count_);
  }

  // step(from, size) for each sub-step in order.
  template <typename Step>
  void for_each(Step&& step) const {
    double from = time_;
    for (std::int64_t k = 1; k <= count_; ++k) {
      const double to = point(k);
      step(from, to - from);
      from = to;
    }
  }

 private:
  double time_;
  double step_size_;
  std::int64_t count_;
};

}  // namespace dualcap::master
