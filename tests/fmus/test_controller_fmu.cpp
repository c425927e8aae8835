// CaptureController at FMU level against the controller library for the same inputs; the
// capture sequence in the FMU state; the servo law and the tracking direction by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "dualcap/controller/capture_controller.hpp"
#include "dualcap/plant/state.hpp"
#include "importer.hpp"

namespace dualcap::test {
namespace {

using namespace dualcap::controller;

std::string joint(int arm, const char* what, int j) {
  std::string s = "arm" + std::to_string(arm + 1);
  s.append(".").append(what).append("[").append(std::to_string(j + 1)).append("]");
  return s;
}

// Robot at Table 2 with slowly varying joint rates, a target drifting up, contact flags that
// give approach -> contact (arm 1) -> tracking (arm 2) -> contact (arm 2) -> tracking (arm 1).
ControllerInputs inputs(int k) {
  static const plant::PlantState start = plant::paper_initial_state(plant::PlantParameters::paper(), 3.0, 0.0);
  ControllerInputs in;
  in.time = k * kStep;  // the hold's reference advances with time
  in.q = start.robot_q();
  for (int i = 0; i < plant::kArmDof; ++i) {
    in.q[3 + i] += 0.001 * k * (i % 2 == 0 ? 1 : -1) * 0.01;
    in.qdot[3 + i] = 0.02 * std::sin(0.01 * k + i);
  }
  in.qdot[2] = 0.001;
  in.target = start.target();
  in.target.position.y() += 0.00002 * k;
  in.target.velocity = {0.005, 0.02};
  in.in_contact = {k >= 30 && k < 45, k >= 120 && k < 130};
  return in;
}

void set_inputs(Slave& s, const ControllerInputs& in) {
  const char* body[] = {"x", "y", "theta", "vx", "vy", "omega"};
  for (int i = 0; i < 3; ++i) {
    s.set(std::string("base.") + body[i], in.q[i]);
    s.set(std::string("base.") + body[3 + i], in.qdot[i]);
  }
  for (int a = 0; a < 2; ++a) {
    for (int j = 0; j < 3; ++j) {
      s.set(joint(a, "q", j), in.q[3 + 3 * a + j]);
      s.set(joint(a, "qd", j), in.qdot[3 + 3 * a + j]);
    }
  }
  s.set("target.x", in.target.position.x());
  s.set("target.y", in.target.position.y());
  s.set("target.theta", in.target.angle);
  s.set("target.vx", in.target.velocity.x());
  s.set("target.vy", in.target.velocity.y());
  s.set("target.omega", in.target.angular_velocity);
  s.set_bool("contact1", in.in_contact[0]);
  s.set_bool("contact2", in.in_contact[1]);
}

void expect_library_result(const Slave& s, const ControllerOutputs& out) {
  for (int a = 0; a < 2; ++a) {
    for (int j = 0; j < 3; ++j) {
      EXPECT_EQ(s.real(joint(a, "tau", j)), out.joint_torque[3 * a + j]);
      EXPECT_EQ(s.real(joint(a, "qd_cmd", j)), out.joint_rate_command[3 * a + j]);
    }
    const std::string hand = "hand" + std::to_string(a + 1);
    EXPECT_EQ(s.real(hand + ".vx_cmd"), out.hand_velocity_command[a].x());
    EXPECT_EQ(s.real(hand + ".vy_cmd"), out.hand_velocity_command[a].y());
    EXPECT_EQ(s.real("manipulability" + std::to_string(a + 1)), out.manipulability[a]);
    EXPECT_EQ(s.integer("impacts" + std::to_string(a + 1)), out.sequence.impacts[a]);
  }
  EXPECT_EQ(s.integer("phase"), static_cast<int>(out.sequence.phase));
  EXPECT_EQ(s.integer("tracking_arm"), out.sequence.tracking_arm + 1);
  EXPECT_EQ(s.boolean("captured"), out.sequence.phase == Phase::captured);
  EXPECT_EQ(s.real("confluence.x"), out.confluence_point.x());
  EXPECT_EQ(s.real("confluence.y"), out.confluence_point.y());
}

TEST(ControllerFmu, MatchesTheLibraryStepByStep) {
  const LoadedFmu fmu(DUALCAP_CONTROLLER_FMU);
  Slave s(fmu, "controller");
  s.initialize();
  CaptureController lib(plant::PlantParameters::paper(), ControllerParameters{});
  std::array<int, 4> phases{};
  for (int k = 0; k < 200; ++k) {
    const ControllerInputs in = inputs(k);
    set_inputs(s, in);
    ASSERT_EQ(s.step(k * kStep, kStep), fmi2OK);
    const ControllerOutputs& out = lib.step(in);
    expect_library_result(s, out);
    ++phases[static_cast<std::size_t>(out.sequence.phase)];
  }
  // The script went through approach, contact and tracking.
  EXPECT_GT(phases[0], 0);
  EXPECT_GT(phases[1], 0);
  EXPECT_GT(phases[2], 0);
  EXPECT_EQ(s.integer("impacts1"), 1);
  EXPECT_EQ(s.integer("impacts2"), 1);
  EXPECT_EQ(s.integer("tracking_arm"), 1);  // arm 2 hit last: arm 1 tracks
}

TEST(ControllerFmu, ParametersInDegreesReachTheLibraryInRadians) {
  const LoadedFmu fmu(DUALCAP_CONTROLLER_FMU);
  Slave s(fmu, "controller");
  ASSERT_EQ(s.setup(), fmi2OK);
  ASSERT_EQ(s.enter_init(), fmi2OK);
  ASSERT_EQ(s.set("control.tracking_angle", 80.0), fmi2OK);
  ASSERT_EQ(s.set("control.speed_ratio", 13.0), fmi2OK);
  ASSERT_EQ(s.set("control.approach_speed", 0.1), fmi2OK);
  ASSERT_EQ(s.set("control.joint_rate_gain", 3.0), fmi2OK);
  ASSERT_EQ(s.exit_init(), fmi2OK);
  ControllerParameters p;
  p.tracking.tracking_angle = 80.0 * std::numbers::pi / 180.0;
  p.tracking.speed_ratio = 13.0;
  p.approach_speed = 0.1;
  p.joint_rate_gain = 3.0;
  CaptureController lib(plant::PlantParameters::paper(), p);
  bool tracked = false;
  for (int k = 0; k < 100; ++k) {
    const ControllerInputs in = inputs(k);
    set_inputs(s, in);
    ASSERT_EQ(s.step(k * kStep, kStep), fmi2OK);
    expect_library_result(s, lib.step(in));
    if (s.integer("phase") == 2) {
      // While tracking, the hand moves along its path l_h, at theta_h from the target's path
      // direction, on either side of it (Eqs. 10, 14, 22; docs/MODEL.md §4, the sense of theta_h).
      const int arm = s.integer("tracking_arm");
      ASSERT_TRUE(arm == 1 || arm == 2);
      const std::string hand = "hand" + std::to_string(arm);
      const double vx = s.real(hand + ".vx_cmd"), vy = s.real(hand + ".vy_cmd");
      const double heading = std::atan2(in.target.velocity.y(), in.target.velocity.x());
      const double ux = std::cos(heading), uy = std::sin(heading);
      const double speed = std::hypot(vx, vy);
      ASSERT_GT(speed, 0.0);
      const double theta = 80.0 * std::numbers::pi / 180.0;
      EXPECT_NEAR(std::abs(vx * uy - vy * ux) / speed, std::sin(theta), 1e-12);
      EXPECT_NEAR(std::abs(vx * ux + vy * uy) / speed, std::cos(theta), 1e-12);
      tracked = true;
    }
  }
  EXPECT_TRUE(tracked);
}

TEST(ControllerFmu, ApproachCommandsAndServoLaw) {
  const LoadedFmu fmu(DUALCAP_CONTROLLER_FMU);
  Slave s(fmu, "controller");
  s.initialize();
  const ControllerInputs in = inputs(0);
  set_inputs(s, in);
  ASSERT_EQ(s.step(0.0, kStep), fmi2OK);
  EXPECT_EQ(s.integer("phase"), 0);
  EXPECT_EQ(s.real("hand1.vx_cmd"), 0.25);  // Table 2: +V_h, -V_h
  EXPECT_EQ(s.real("hand2.vx_cmd"), -0.25);
  EXPECT_EQ(s.real("hand1.vy_cmd"), 0.0);
  for (int a = 0; a < 2; ++a) {
    for (int j = 0; j < 3; ++j) {
      // tau = G (phidot_d - phidot), G = 2 N m s/rad, inside the 50 N m limit.
      const double expected = 2.0 * (s.real(joint(a, "qd_cmd", j)) - in.qdot[3 + 3 * a + j]);
      EXPECT_NEAR(s.real(joint(a, "tau", j)), expected, 1e-12);
    }
  }
  EXPECT_GT(s.real("manipulability1"), 1e-3);
  // Both hands in contact: the grasp (phase 4); each hand closes in towards the target centre
  // at capture.squeeze_speed (0.02 m/s) on top of the velocity the base carries at its tip.
  s.set_bool("contact1", true);
  s.set_bool("contact2", true);
  ASSERT_EQ(s.step(kStep, kStep), fmi2OK);
  EXPECT_FALSE(s.boolean("captured"));
  EXPECT_EQ(s.integer("phase"), 4);
  plant::RobotKinematics kin;
  plant::RobotModel(plant::PlantParameters::paper()).evaluate_control(in.q, in.qdot, kin);
  for (int k = 1; k <= 2; ++k) {
    const std::string hand = "hand" + std::to_string(k);
    const Vec2 tip = kin.tips[static_cast<std::size_t>(k - 1)].pose_twist.position;
    const Vec2 carried = in.qdot.head<2>() + in.qdot[2] * Vec2(-(tip.y() - in.q[1]), tip.x() - in.q[0]);
    const double rx = s.real(hand + ".vx_cmd") - carried.x(), ry = s.real(hand + ".vy_cmd") - carried.y();
    EXPECT_NEAR(std::hypot(rx, ry), 0.02, 1e-12) << hand;
    // Towards the target centre: hand 1 is left of it, hand 2 right.
    EXPECT_EQ(rx > 0.0, k == 1) << hand;
  }
  // A contact that opens before the hold time: the grasp failed, counted, back to impacts.
  s.set_bool("contact1", false);
  ASSERT_EQ(s.step(2 * kStep, kStep), fmi2OK);
  EXPECT_EQ(s.integer("phase"), 1);
  EXPECT_EQ(s.integer("failed_grasps"), 1);
}

TEST(ControllerFmu, TheEarlierCaptureRuleCapturesAtTheFirstStepWithBothContacts) {
  const LoadedFmu fmu(DUALCAP_CONTROLLER_FMU);
  Slave s(fmu, "controller");
  ASSERT_EQ(s.setup(), fmi2OK);
  ASSERT_EQ(s.enter_init(), fmi2OK);
  ASSERT_EQ(s.set_int("capture.rule", 0), fmi2OK);
  ASSERT_EQ(s.exit_init(), fmi2OK);
  s.set_bool("contact1", true);
  s.set_bool("contact2", true);
  ASSERT_EQ(s.step(0.0, kStep), fmi2OK);
  EXPECT_TRUE(s.boolean("captured"));
  EXPECT_EQ(s.integer("phase"), 3);
  s.set_bool("contact1", false);
  ASSERT_EQ(s.step(kStep, kStep), fmi2OK);
  EXPECT_TRUE(s.boolean("captured")) << "terminal";
}

TEST(ControllerFmu, SequenceStateIsPartOfTheFmuState) {
  const LoadedFmu fmu(DUALCAP_CONTROLLER_FMU);
  Slave s(fmu, "controller");
  s.initialize();
  for (int k = 0; k < 60; ++k) {  // approach, contact of arm 1, tracking by arm 2
    set_inputs(s, inputs(k));
    ASSERT_EQ(s.step(k * kStep, kStep), fmi2OK);
  }
  ASSERT_EQ(s.integer("phase"), 2);
  ASSERT_EQ(s.integer("tracking_arm"), 2);
  fmi2FMUstate state = nullptr;
  ASSERT_EQ(fmu.lib().GetFMUstate(s.component(), &state), fmi2OK);
  // A second impact of arm 1, then restore: no impact ever happened.
  ControllerInputs hit = inputs(60);
  hit.in_contact = {true, false};
  set_inputs(s, hit);
  ASSERT_EQ(s.step(60 * kStep, kStep), fmi2OK);
  ASSERT_EQ(s.integer("impacts1"), 2);
  ASSERT_EQ(s.integer("phase"), 1);
  ASSERT_EQ(fmu.lib().SetFMUstate(s.component(), state), fmi2OK);
  EXPECT_EQ(s.integer("impacts1"), 1);
  EXPECT_EQ(s.integer("phase"), 2);
  set_inputs(s, inputs(60));
  ASSERT_EQ(s.step(60 * kStep, kStep), fmi2OK);
  EXPECT_EQ(s.integer("phase"), 2);  // the restored sequence continues tracking
  EXPECT_EQ(s.integer("impacts1"), 1);
  fmu.lib().FreeFMUstate(s.component(), &state);
}

TEST(ControllerFmu, TheHoldAndTheTouchesArePartOfTheFmuState) {
  // Restored mid-run, the unit continues with the same torques bit for bit: the held arm's
  // reference and engagement, the touches' times and the sequence all come back. Arm 1's touch
  // outlasts the longest impact (a resting target), so its start time decides when arm 2 tracks.
  const auto at = [](int k) {
    ControllerInputs in = inputs(k);
    in.in_contact = {k >= 30 && k < 400, false};
    return in;
  };
  const LoadedFmu fmu(DUALCAP_CONTROLLER_FMU);
  Slave s(fmu, "controller");
  s.initialize();
  for (int k = 0; k < 40; ++k) {  // into arm 1's contact: both arms held
    set_inputs(s, at(k));
    ASSERT_EQ(s.step(k * kStep, kStep), fmi2OK);
  }
  ASSERT_EQ(s.integer("phase"), 1);
  fmi2FMUstate state = nullptr;
  ASSERT_EQ(fmu.lib().GetFMUstate(s.component(), &state), fmi2OK);
  const auto run_on = [&] {
    std::vector<double> torques;
    std::vector<int> phases;
    for (int k = 40; k < 420; ++k) {  // the resting contact, arm 2 tracking, the contact's end
      set_inputs(s, at(k));
      EXPECT_EQ(s.step(k * kStep, kStep), fmi2OK);
      phases.push_back(s.integer("phase"));
      for (int a = 0; a < 2; ++a) {
        for (int j = 0; j < 3; ++j) torques.push_back(s.real(joint(a, "tau", j)));
      }
    }
    EXPECT_EQ(phases[279 - 40], 1);  // the impact lasts 0.25 s ...
    EXPECT_EQ(phases[281 - 40], 2);  // ... then arm 2 tracks while the target rests on hand 1
    return torques;
  };
  const std::vector<double> first = run_on();
  ASSERT_EQ(fmu.lib().SetFMUstate(s.component(), state), fmi2OK);
  const std::vector<double> again = run_on();
  EXPECT_EQ(again, first);
  fmu.lib().FreeFMUstate(s.component(), &state);
}

TEST(ControllerFmu, InitializationPreviewDoesNotAdvanceTheSequence) {
  const LoadedFmu fmu(DUALCAP_CONTROLLER_FMU);
  Slave s(fmu, "controller");
  ASSERT_EQ(s.setup(), fmi2OK);
  ASSERT_EQ(s.enter_init(), fmi2OK);
  s.set_bool("contact1", true);
  EXPECT_EQ(s.integer("phase"), 1);  // outputs follow the inputs in initialization mode
  EXPECT_EQ(s.integer("impacts1"), 1);
  ASSERT_EQ(s.exit_init(), fmi2OK);
  ASSERT_EQ(s.step(0.0, kStep), fmi2OK);
  EXPECT_EQ(s.integer("impacts1"), 1);  // counted once, by the first step
}

}  // namespace
}  // namespace dualcap::test
