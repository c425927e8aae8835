#include "dualcap/master/algorithm/communication_grid.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "dualcap/master/model/value_text.hpp"

namespace dualcap::master {
namespace {

void require(bool condition, const std::string& field, double value, const std::string& rule) {
  if (!condition) {
    throw std::invalid_argument(field + " must be " + rule + " (got " + model::to_text(value) + ")");
  }
}

}  // namespace

CommunicationGrid::CommunicationGrid(double start, double stop, double step, bool shorter_last_step_allowed)
    : start_(start), stop_(stop), step_(step) {
  require(std::isfinite(start), "start time", start, "finite");
  require(std::isfinite(stop), "stop time", stop, "finite");
  require(std::isfinite(step) && step > 0.0, "communication step", step, "finite and > 0");
  require(stop >= start, "stop time", stop, "not before the start time " + model::to_text(start));
  const double ratio = (stop - start) / step;
  require(ratio <= 1e12, "communication step", step, "at most 1e12 steps from start to stop");
  const double nearest = std::round(ratio);
  if (stop == start || (nearest >= 1.0 && std::abs(ratio - nearest) <= kGridTolerance)) {
    steps_ = static_cast<std::int64_t>(nearest);
    return;
  }
  steps_ = static_cast<std::int64_t>(std::floor(ratio)) + 1;
  shortened_ = true;
  if (!shorter_last_step_allowed) {
    throw std::invalid_argument(
        "stop time " + model::to_text(stop) + " is not start + n * step (start " + model::to_text(start) +
        ", step " + model::to_text(step) + ") and the last step cannot be shortened "
        "(canHandleVariableCommunicationStepSize is false): choose the stop time or the step so "
        "that (stop - start) / step is an integer");
  }
}

}  // namespace dualcap::master
