#include "dualcap/sweep/run_engine.hpp"

#include <memory>
#include <stdexcept>

#include "dualcap/plant/robot_model.hpp"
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

scenario::PointObserver trajectory_points(const plant::PlantParameters& plant, RunObserver* observer) {
  if (observer == nullptr) return {};
  // Made once per run; each point fills them in place (no allocation per point).
  struct Scratch {
    plant::RobotModel model;
    plant::RobotKinematics kin;
    TrajectoryRow row;
  };
  auto scratch = std::make_shared<Scratch>(Scratch{plant::RobotModel(plant), {}, {}});
  return [scratch, observer](const scenario::CapturePoint& p) {
    Scratch& s = *scratch;
    s.model.evaluate(p.state.robot_q(), p.state.robot_qdot(), s.kin);
    TrajectoryRow& row = s.row;
    row.time = p.signals.outcome.time;
    row.state = p.state;
    row.joints = s.kin.joints;
    row.base_corners = s.kin.base_corners;
    row.in_contact = p.signals.outcome.in_contact;
    row.normal_force = p.signals.normal_force;
    row.base_distance = p.signals.outcome.base_distance;
    row.phase = p.phase;
    row.impacts = p.signals.impacts;
    observer->on_point(p.signals, row);
  };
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
