#include "dualcap/master/algorithm/step_checks.hpp"

#include <cmath>
#include <stdexcept>

#include "dualcap/master/algorithm/communication_grid.hpp"
#include "dualcap/master/model/value_text.hpp"

namespace dualcap::master {

using model::to_text;

void check_step_fits_run(double duration, double step, bool force, const StepCheckNames& names) {
  if (!std::isfinite(duration) || !std::isfinite(step) || duration <= 0.0 || step <= 0.0) return;
  if (step > duration * (1.0 + CommunicationGrid::kGridTolerance)) {
    throw std::invalid_argument(std::string(names.step) + " " + to_text(step) + " s is longer than " +
                                std::string(names.duration) + " (" + to_text(duration) +
                                " s): the run would have no communication point inside it; choose a step of at most " +
                                to_text(duration) + " s");
  }
  const double steps = duration / step;
  if (!force && steps > static_cast<double>(kStepCountLimit)) {
    throw std::invalid_argument(std::string(names.step) + " " + to_text(step) + " s over " + std::string(names.duration) +
                                " (" + to_text(duration) + " s) is " + to_text(std::round(steps)) +
                                " communication steps, more than the limit of " + std::to_string(kStepCountLimit) +
                                " (hours of computing): choose a coarser step, or add " + std::string(names.force) +
                                " to run it anyway");
  }
}

std::optional<std::string> step_accuracy_warning(double step, std::string_view step_name) {
  if (!std::isfinite(step) || step <= 0.0) return std::nullopt;
  if (step >= kAccuracyTableFinestStep / 10.0 && step <= kAccuracyTableCoarsestStep * 2.0) return std::nullopt;
  return std::string(step_name) + " " + to_text(step) + " s is far outside the steps whose coupling error `dualcap accuracy` " +
         "measures (" + to_text(kAccuracyTableFinestStep) + " .. " + to_text(kAccuracyTableCoarsestStep) + " s): " +
         (step > kAccuracyTableCoarsestStep ? "the contact and the capture may be resolved wrongly"
                                            : "the results are unchecked there, and the run is slow");
}

void check_output_interval(double interval, double step, std::string_view name) {
  const double ratio = interval / step;
  const double nearest = std::round(ratio);
  if (!std::isfinite(interval) || interval <= 0.0 || nearest < 1.0 ||
      std::abs(ratio - nearest) > CommunicationGrid::kGridTolerance) {
    throw std::invalid_argument(std::string(name) + " must be a positive integer multiple of the communication step " +
                                to_text(step) + " (got " + to_text(interval) + ")");
  }
}

}  // namespace dualcap::master
