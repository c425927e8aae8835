#include "ode_solver.hpp"

namespace dualcap::plant::detail {

void SolverLog::record(int error_code, const char* /*module*/, const char* function, char* message,
                       void* self) {
  auto& log = *static_cast<SolverLog*>(self);
  // A warning must not hide the error that ends the integration.
  if (error_code >= 0 && log.code_ < 0) return;
  log.code_ = error_code;
  std::size_t n = 0;
  const auto append = [&](const char* text) {
    for (; text != nullptr && *text != '\0' && n + 1 < log.text_.size(); ++text)
      log.text_[n++] = *text;
  };
  append(function);
  append(": ");
  append(message);
  log.text_[n] = '\0';
}

}  // namespace dualcap::plant::detail
