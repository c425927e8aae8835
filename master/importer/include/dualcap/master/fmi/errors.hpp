// The errors of fmi2 calls. LoadError, which loading an FMU throws as model/, ssp/ and system/
// do, is in dualcap/master/errors.hpp (included here, so that a user of fmi/ has both).
#pragma once

#include <stdexcept>
#include <string>

#include "dualcap/master/errors.hpp"
#include "dualcap/master/fmi/fmi2_abi.hpp"

namespace dualcap::master {

// An fmi2 function returned fmi2Error, fmi2Fatal or fmi2Pending (or fmi2Warning where the
// caller asked for strictness). what() names the instance, the function, the status and the
// FMU's last log message.
class FmiCallError : public std::runtime_error {
 public:
  FmiCallError(const std::string& message, const char* function, fmi2::fmi2Status status)
      : std::runtime_error(message), function_(function), status_(status) {}
  [[nodiscard]] const char* function() const noexcept { return function_; }
  [[nodiscard]] fmi2::fmi2Status status() const noexcept { return status_; }

 private:
  const char* function_;
  fmi2::fmi2Status status_;
};

// fmi2DoStep returned fmi2Discard: the FMU could not complete the step but its state up to
// last_successful_time is valid (FMI 2.0.5 section 4.2.3). Distinct from a failure because a
// master may stop cleanly there, or retry with a smaller step.
class FmiDiscard : public FmiCallError {
 public:
  FmiDiscard(const std::string& message, const char* function, double last_successful_time)
      : FmiCallError(message, function, fmi2::fmi2Discard),
        last_successful_time_(last_successful_time) {}
  [[nodiscard]] double last_successful_time() const noexcept { return last_successful_time_; }

 private:
  double last_successful_time_;
};

[[nodiscard]] const char* to_string(fmi2::fmi2Status status) noexcept;

}  // namespace dualcap::master
