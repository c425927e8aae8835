// The signals a capture run is judged and drawn from, named as in the capture system
// (component.variable): the plant's positions and rates in PlantState order, then what the
// contact and the controller computed. Both engines offer them under these names; the run's
// observer (scenario/capture_run.hpp) finds them by name.
#pragma once

#include <array>
#include <cstddef>
#include <string_view>

#include "dualcap/master/model/model_description.hpp"
#include "dualcap/plant/state.hpp"

namespace dualcap::direct {

struct CaptureChannel {
  std::string_view name;
  master::model::VariableType type;
};

// What the contact and the controller report, in the order of kUnitChannels.
enum class UnitSignal {
  contact1, contact2, normal_force1, normal_force2, base_distance,
  phase, impacts1, impacts2, tracking_arm, confluence_x, confluence_y, count
};

namespace detail {
using master::model::VariableType;
constexpr CaptureChannel real(std::string_view name) { return {name, VariableType::Real}; }
}  // namespace detail

inline constexpr std::array<CaptureChannel, plant::kPlantDof> kPlantPositionChannels{
    detail::real("plant.base.x"),    detail::real("plant.base.y"),    detail::real("plant.base.theta"),
    detail::real("plant.arm1.q[1]"), detail::real("plant.arm1.q[2]"), detail::real("plant.arm1.q[3]"),
    detail::real("plant.arm2.q[1]"), detail::real("plant.arm2.q[2]"), detail::real("plant.arm2.q[3]"),
    detail::real("plant.target.x"),  detail::real("plant.target.y"),  detail::real("plant.target.theta")};
inline constexpr std::array<CaptureChannel, plant::kPlantDof> kPlantRateChannels{
    detail::real("plant.base.vx"),    detail::real("plant.base.vy"),    detail::real("plant.base.omega"),
    detail::real("plant.arm1.qd[1]"), detail::real("plant.arm1.qd[2]"), detail::real("plant.arm1.qd[3]"),
    detail::real("plant.arm2.qd[1]"), detail::real("plant.arm2.qd[2]"), detail::real("plant.arm2.qd[3]"),
    detail::real("plant.target.vx"),  detail::real("plant.target.vy"),  detail::real("plant.target.omega")};
inline constexpr std::array<CaptureChannel, static_cast<std::size_t>(UnitSignal::count)> kUnitChannels{{
    {"contact.contact1", detail::VariableType::Boolean},
    {"contact.contact2", detail::VariableType::Boolean},
    detail::real("contact.normal_force1"),
    detail::real("contact.normal_force2"),
    detail::real("contact.base_distance"),
    {"controller.phase", detail::VariableType::Integer},     // controller::Phase as its number
    {"controller.impacts1", detail::VariableType::Integer},
    {"controller.impacts2", detail::VariableType::Integer},
    {"controller.tracking_arm", detail::VariableType::Integer},  // 0 none, 1, 2
    detail::real("controller.confluence.x"),
    detail::real("controller.confluence.y")}};

// All of them, positions, rates, unit signals: the position of a name in this order is its
// channel in InProcessSimulation.
inline constexpr std::size_t kCaptureChannelCount =
    kPlantPositionChannels.size() + kPlantRateChannels.size() + kUnitChannels.size();
[[nodiscard]] constexpr CaptureChannel capture_channel(std::size_t i) {
  if (i < kPlantPositionChannels.size()) return kPlantPositionChannels[i];
  i -= kPlantPositionChannels.size();
  if (i < kPlantRateChannels.size()) return kPlantRateChannels[i];
  return kUnitChannels[i - kPlantRateChannels.size()];
}
[[nodiscard]] constexpr std::size_t unit_channel_index(UnitSignal s) {
  return 2 * plant::kPlantDof + static_cast<std::size_t>(s);
}

}  // namespace dualcap::direct
