// validate(): every bad parameter is rejected with std::invalid_argument naming the field and
// the value; the defaults pass.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "dualcap/controller/capture_controller.hpp"

namespace dualcap::controller {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

struct BadValue {
  std::string field;  // as it must appear in the message
  std::string value;  // as it must appear after "got "
  std::function<void(ControllerParameters&)> apply;
};

std::string rejection(const ControllerParameters& p) {
  try {
    p.validate();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return {};
}

TEST(ControllerParameters, DefaultsAreValid) {
  EXPECT_NO_THROW(ControllerParameters{}.validate());
  EXPECT_NO_THROW(PathTrackingParameters{}.validate());
}

TEST(ControllerParameters, EachBadFieldIsNamedWithItsValue) {
  const std::vector<BadValue> cases{
      {"tracking.tracking_angle", "-0.1", [](auto& p) { p.tracking.tracking_angle = -0.1; }},
      {"tracking.tracking_angle", "3.5", [](auto& p) { p.tracking.tracking_angle = 3.5; }},
      {"tracking.speed_ratio", "0", [](auto& p) { p.tracking.speed_ratio = 0.0; }},
      {"tracking.speed_ratio", "nan", [](auto& p) { p.tracking.speed_ratio = kNaN; }},
      {"tracking.contact_angle", "inf", [](auto& p) { p.tracking.contact_angle = kInf; }},
      {"tracking.target_radius", "-0.1", [](auto& p) { p.tracking.target_radius = -0.1; }},
      {"tracking.confluence_offset", "-0.01",
       [](auto& p) { p.tracking.confluence_offset = -0.01; }},
      {"tracking.rest_speed", "-1", [](auto& p) { p.tracking.rest_speed = -1.0; }},
      {"tracking.rest_velocity", "0", [](auto& p) { p.tracking.rest_velocity = 0.0; }},
      {"tracking.max_hand_speed", "-2", [](auto& p) { p.tracking.max_hand_speed = -2.0; }},
      {"approach_speed", "-0.25", [](auto& p) { p.approach_speed = -0.25; }},
      {"joint_rate_gain", "0", [](auto& p) { p.joint_rate_gain = 0.0; }},
      {"joint_rate_gain", "-inf", [](auto& p) { p.joint_rate_gain = -kInf; }},
      {"max_joint_torque", "-50", [](auto& p) { p.max_joint_torque = -50.0; }},
      {"singularity_damping", "-0.001", [](auto& p) { p.singularity_damping = -1e-3; }},
      {"manipulability_threshold", "nan", [](auto& p) { p.manipulability_threshold = kNaN; }},
  };
  for (const BadValue& c : cases) {
    ControllerParameters p;
    c.apply(p);
    const std::string message = rejection(p);
    ASSERT_FALSE(message.empty()) << c.field << " = " << c.value << " was accepted";
    EXPECT_EQ(message.rfind(c.field + " ", 0), 0u) << message;  // the message starts with it
    EXPECT_NE(message.find("(got " + c.value + ")"), std::string::npos) << message;
  }
}

TEST(ControllerParameters, TrackingParametersAloneNameTheirField) {
  PathTrackingParameters p;
  p.speed_ratio = -3.0;
  try {
    p.validate();
    FAIL() << "accepted speed_ratio = -3";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "speed_ratio must be finite and > 0 (got -3)");
  }
}

TEST(ControllerParameters, BoundaryValuesAreAccepted) {
  ControllerParameters p;
  p.tracking.tracking_angle = 0.0;  // parallel paths: a defined case
  p.approach_speed = 0.0;           // robot starts holding
  p.singularity_damping = 0.0;
  p.manipulability_threshold = 0.0;  // no damping
  EXPECT_NO_THROW(p.validate());
  p.tracking.tracking_angle = std::acos(-1.0);
  EXPECT_NO_THROW(p.validate());
}

}  // namespace
}  // namespace dualcap::controller
