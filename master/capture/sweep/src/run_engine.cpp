#include "dualcap/sweep/run_engine.hpp"

#include <memory>
#include <stdexcept>

#include "dualcap/sweep/direct_engine.hpp"
#include "dualcap/sweep/fmu_engine.hpp"

namespace dualcap::sweep {

std::optional<EngineKind> parse_engine_kind(std::string_view text) noexcept {
  if (text == "direct") return EngineKind::direct;
  if (text == "fmu") return EngineKind::fmu;
  return std::nullopt;
}

std::string_view to_string(EngineKind kind) noexcept {
  switch (kind) {
    case EngineKind::direct: return "direct";
    case EngineKind::fmu: return "fmu";
  }
  return "?";
}

EngineFactory engine_factory(EngineKind kind, const EngineOptions& options) {
  switch (kind) {
    case EngineKind::direct: return [] { return std::make_unique<DirectEngine>(); };
    case EngineKind::fmu: {
      const std::filesystem::path system =
          options.system_file.empty() ? default_capture_system() : std::filesystem::path(options.system_file);
      if (!std::filesystem::exists(system)) {
        throw MissingSystemError(system);
      }
      return [system, strict = options.strict] { return std::make_unique<FmuEngine>(system, strict); };
    }
  }
  throw std::invalid_argument("unknown engine");
}

}  // namespace dualcap::sweep
