#include "dualcap/master/fmi/errors.hpp"

namespace dualcap::master {

const char* to_string(fmi2::fmi2Status status) noexcept {
  switch (status) {
    case fmi2::fmi2OK: return "fmi2OK";
    case fmi2::fmi2Warning: return "fmi2Warning";
    case fmi2::fmi2Discard: return "fmi2Discard";
    case fmi2::fmi2Error: return "fmi2Error";
    case fmi2::fmi2Fatal: return "fmi2Fatal";
    case fmi2::fmi2Pending: return "fmi2Pending";
  }
  return "(invalid fmi2Status)";
}

}  // namespace dualcap::master
