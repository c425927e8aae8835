// The capture sequence's physics on the in-process path (docs/MODEL.md §3, §4, §5.4): a held hand
// that holds, the momentum of a first impact, a resting target approached, a grasp that stops the
// target on the robot, and a law that is mirror-symmetric between the arms.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "dualcap/controller/capture_controller.hpp"
#include "dualcap/direct/direct_simulation.hpp"
#include "dualcap/scenario/direct_run.hpp"

using namespace dualcap;

namespace {

constexpr double kStep = 1e-3;

// The contact law's own impact against one mass, integrated finely: what a hand that holds
// perfectly still would give (clamped spring-damper, docs/MODEL.md §3).
struct OneMassImpact {
  double restitution, overlap_duration;
};
OneMassImpact one_mass_impact(double mass, const contact::ContactParameters& c, double speed) {
  const double dt = 1e-7;
  double delta = 0.0, rate = speed, t = 0.0;
  do {
    const double force = std::max(0.0, c.stiffness * delta + c.damping * rate);
    rate -= dt * force / mass;
    delta += dt * rate;
    t += dt;
  } while (delta > 0.0);
  return {-rate / speed, t};
}

// One impact of a hand, as seen at the communication points.
struct Impact {
  double start = 0.0, end = 0.0;
  double speed_in = 0.0, speed_out = 0.0;  // relative normal speed, m/s
  Vec2 target_velocity_out = Vec2::Zero();
};

// Runs until arm `arm`'s first contact has ended and returns it.
std::optional<Impact> first_impact_of(const direct::Setup& s, int arm, double until) {
  direct::DirectSimulation sim(s);
  const auto k = static_cast<std::size_t>(arm);
  std::optional<Impact> impact;
  double rate_before = 0.0;
  while (sim.time() < until) {
    const direct::StepSignals& p = sim.signals();
    const contact::ContactResult& c = p.contacts[k];
    if (c.in_contact && !impact) {
      impact = Impact{.start = p.time, .speed_in = rate_before};
    } else if (!c.in_contact && impact) {
      impact->end = p.time;
      impact->speed_out = -c.penetration_rate;
      impact->target_velocity_out = p.state.target().velocity;
      return impact;
    }
    rate_before = c.penetration_rate;
    if (!sim.advance(p.time + kStep).ok) return std::nullopt;
  }
  return std::nullopt;
}

direct::Setup target_sent_at_held_hand(double speed) {
  direct::Setup s = direct::Setup::paper(65.0, 7.0, 0.0);  // V_h = 0: the arms start at rest
  s.initial.target_offset = Vec2::Zero();
  s.initial.target_spin = 0.0;
  s.initial.target_velocity = Vec2(-speed, 0.0);  // towards hand 1
  return s;
}

}  // namespace

class HeldHand : public ::testing::TestWithParam<double> {};

TEST_P(HeldHand, ReboundsWithTheContactLawsRestitution) {
  // The target sent at hand 1 of an arm at rest: the contact phase holds both arms, and the
  // wrist's spring-damper, not the servo, sets the rebound (docs/MODEL.md §4, "Held arms"). The
  // arm's own mass makes the effective mass a little lower than the target's 3.55 kg.
  const double speed = GetParam();
  const direct::Setup s = target_sent_at_held_hand(speed);
  const std::optional<Impact> impact = first_impact_of(s, 0, 3.0);
  ASSERT_TRUE(impact.has_value());
  const OneMassImpact law = one_mass_impact(s.plant.target.mass, s.contact, speed);
  EXPECT_NEAR(impact->speed_in, speed, 0.02 * speed);
  const double restitution = impact->speed_out / impact->speed_in;
  EXPECT_NEAR(restitution, law.restitution, 0.1 * law.restitution) << "law " << law.restitution;
  EXPECT_NEAR(impact->end - impact->start, law.overlap_duration, 0.1 * law.overlap_duration);
  // The target leaves the way it came: the held hand did not absorb it.
  EXPECT_GT(impact->target_velocity_out.x(), 0.7 * speed);
}

TEST_P(HeldHand, TheRateServoAloneAbsorbsTheTarget) {
  // The earlier reading (hold_stiffness = 0): the same target is absorbed by the yielding arm.
  const double speed = GetParam();
  direct::Setup s = target_sent_at_held_hand(speed);
  s.control.hold_stiffness = 0.0;
  const std::optional<Impact> impact = first_impact_of(s, 0, 3.0);
  ASSERT_TRUE(impact.has_value());
  EXPECT_LT(impact->speed_out / impact->speed_in, 0.5);
}

INSTANTIATE_TEST_SUITE_P(AtThreeSpeeds, HeldHand, ::testing::Values(0.05, 0.15, 0.3));

TEST(FirstImpact, TheTargetsSpeedGrowsWithVh) {
  // The default start: hand 2 touches first (the target 5 mm towards it), and both arms stop
  // (docs/MODEL.md §4, "Momentum at impact"). The speed handed to the target grows with V_h.
  std::vector<double> speeds;
  for (const double v_h : {0.05, 0.15, 0.3}) {
    const direct::Setup s = direct::Setup::paper(65.0, 7.0, v_h);
    const std::optional<Impact> impact = first_impact_of(s, 1, 2.0);
    ASSERT_TRUE(impact.has_value()) << v_h;
    speeds.push_back(impact->target_velocity_out.norm());
    EXPECT_LT(impact->target_velocity_out.x(), 0.0) << "pushed towards hand 1";
  }
  EXPECT_GT(speeds[0], 0.0);
  EXPECT_GT(speeds[1], 1.5 * speeds[0]);
  EXPECT_GT(speeds[2], 1.5 * speeds[1]);
}

TEST(FirstImpact, AnArmStoppedByItsServoHandsTheTargetMoreMomentumThanOneHeldAtOnce) {
  // docs/MODEL.md §4, "Momentum at impact": the stiffness engages once the hand has stopped;
  // engaged at the first contact it stops the hand within about 20 ms and the wrist spring
  // barely compresses.
  direct::Setup s = direct::Setup::paper(65.0, 7.0, 0.25);
  const std::optional<Impact> servo = first_impact_of(s, 1, 2.0);
  s.control.hold_engage_speed = 0.0;
  const std::optional<Impact> at_once = first_impact_of(s, 1, 2.0);
  ASSERT_TRUE(servo && at_once);
  EXPECT_GT(servo->target_velocity_out.norm(), 0.04);
  EXPECT_LT(at_once->target_velocity_out.norm(), 0.02);
  EXPECT_LT(at_once->end - at_once->start, servo->end - servo->start);
}

TEST(FirstImpact, OneHandTouchesFirstAtEveryVhOfTheGrid) {
  for (const double v_h : {0.05, 0.1, 0.15, 0.2, 0.25, 0.3}) {
    const direct::Setup s = direct::Setup::paper(65.0, 7.0, v_h);
    const std::optional<Impact> impact = first_impact_of(s, 1, 2.0);
    ASSERT_TRUE(impact.has_value());
    // Hand 1 has not touched by the end of hand 2's first impact.
    direct::DirectSimulation sim(s);
    bool hand1 = false;
    while (sim.time() < impact->end) {
      hand1 = hand1 || sim.signals().contacts[0].in_contact;
      ASSERT_TRUE(sim.advance(sim.time() + kStep).ok);
    }
    EXPECT_FALSE(hand1) << "V_h " << v_h;
  }
}

TEST(RestingTarget, IsApproachedAtVh) {
  // Tracking with the target at rest: Eq. (19) gives zero, so the hand heads for the aim point
  // at V_h, the speed of step (1) (docs/MODEL.md §4).
  const direct::Setup s = direct::Setup::paper(65.0, 7.0, 0.15);
  controller::CaptureController c(s.plant, s.control);
  controller::SequenceState tracking;
  tracking.phase = controller::Phase::tracking;
  tracking.tracking_arm = 1;
  c.set_sequence_state(tracking);
  const plant::PlantState x = s.initial_state();
  controller::ControllerInputs in{.time = 1.0, .q = x.robot_q(), .qdot = plant::RobotVector::Zero(),
                                  .target = x.target()};
  in.target.velocity = Vec2::Zero();
  const controller::ControllerOutputs& out = c.step(in);
  EXPECT_NEAR(out.hand_velocity_command[1].norm(), 0.15, 1e-12);
  EXPECT_LT(out.hand_velocity_command[1].x(), 0.0) << "towards the target";
  EXPECT_EQ(out.hand_velocity_command[0], Vec2::Zero());
  // The earlier reading holds still.
  direct::Setup earlier = s;
  earlier.control.rest_at_approach_speed = false;
  controller::CaptureController e(earlier.plant, earlier.control);
  e.set_sequence_state(tracking);
  EXPECT_EQ(e.step(in).hand_velocity_command[1], Vec2::Zero());
}

// The target's motion relative to the base through the grasp phase of a run.
struct GraspTrace {
  scenario::RunSummary summary;
  std::vector<double> spin;  // |omega_t - omega_b| at each point of the first grasp, rad/s
};
GraspTrace grasp_from_a_double_touch(controller::GraspFrame frame) {
  // Both hands reach the centred target in the same step (V_h 0.05 m/s): the grasp begins with
  // the target spinning at 3 rad/s.
  direct::Setup s = direct::Setup::paper(65.0, 7.0, 0.05);
  s.initial.target_offset = Vec2::Zero();
  s.control.grasp.frame = frame;
  scenario::RunOptions options;
  options.rules.end_time = 4.0;
  GraspTrace trace;
  bool ended = false;
  trace.summary = scenario::run_direct(s, options, [&](const scenario::CapturePoint& p) {
    // The grasp's points and the first captured one.
    if (ended) return;
    if (p.phase != controller::Phase::grasp) {
      ended = !trace.spin.empty();
      if (p.phase != controller::Phase::captured || !ended) return;
    }
    const BodyState2 base{p.state.q.head<2>(), p.state.q[2], p.state.qdot.head<2>(), p.state.qdot[2]};
    trace.spin.push_back(std::abs(controller::relative_motion(base, p.state.target()).spin));
  });
  return trace;
}

TEST(Grasp, TheTargetsSpinOnTheRobotDecaysUntilItHolds) {
  // Closing in relative to the robot: the contacts' friction brakes the target's motion on the
  // base, and the grasp is confirmed (docs/MODEL.md §5.4).
  const GraspTrace t = grasp_from_a_double_touch(controller::GraspFrame::robot);
  ASSERT_EQ(t.summary.verdict.outcome, scenario::Outcome::capture) << t.summary.verdict.reason;
  ASSERT_GE(t.spin.size(), 250u);
  EXPECT_GT(t.spin.front(), 2.9);
  EXPECT_LT(t.spin.back(), 0.1);
  const std::size_t quarter = t.spin.size() / 4;
  for (std::size_t i = quarter; i + quarter <= t.spin.size(); i += quarter) {
    EXPECT_LT(t.spin[i + quarter - 1], t.spin[i - 1]) << "quarter ending at point " << i + quarter;
  }
}

TEST(Grasp, MovingWithTheTargetEscortsItAway) {
  // The earlier reading (the hands at the target's velocity plus the squeeze): nothing damps the
  // target's motion on the robot, and the grasp does not hold.
  const GraspTrace t = grasp_from_a_double_touch(controller::GraspFrame::target);
  EXPECT_NE(t.summary.verdict.outcome, scenario::Outcome::capture);
}

// Sec. 4.2 (5): once the grasp holds, it is kept. Case 3 run on to 20 s: both hands stay on the
// target, the arms stay still on the robot, and the grip neither grows nor opens (a squeeze kept
// up after the capture pressed the tips on until the target slipped out at 14.6 s and arm 1
// whipped at 13 rad/s).
TEST(Grasp, OnceItHoldsTheGraspIsKept) {
  direct::Setup s = direct::Setup::paper(65.0, 7.0, 0.25);
  scenario::RunOptions options;
  options.rules.end_time = 20.0;
  options.stop_when_decided = false;
  double captured_at = -1.0, fastest_joint = 0.0, weakest = 1e9, strongest = 0.0;
  bool both_touch = true;
  const scenario::RunSummary summary = scenario::run_direct(s, options, [&](const scenario::CapturePoint& p) {
    if (p.phase != controller::Phase::captured) return;
    if (captured_at < 0.0) captured_at = p.signals.outcome.time;
    if (p.signals.outcome.time < captured_at + 0.5) return;  // the grip settles
    both_touch = both_touch && p.signals.outcome.in_contact[0] && p.signals.outcome.in_contact[1];
    fastest_joint = std::max(fastest_joint, p.state.qdot.segment<plant::kArmDof>(3).cwiseAbs().maxCoeff());
    weakest = std::min({weakest, p.signals.normal_force[0], p.signals.normal_force[1]});
    strongest = std::max({strongest, p.signals.normal_force[0], p.signals.normal_force[1]});
  });
  ASSERT_EQ(summary.verdict.outcome, scenario::Outcome::capture) << summary.verdict.reason;
  ASSERT_GT(captured_at, 0.0);
  ASSERT_LT(captured_at, 15.0);
  EXPECT_TRUE(both_touch) << "a hand let go of the captured target";
  EXPECT_LT(fastest_joint, 0.1) << "rad/s";
  EXPECT_GT(weakest, 0.1) << "N";
  EXPECT_LT(strongest, 1.0) << "N";
}

TEST(MirrorSymmetry, SpinningTheTargetTheOtherWayMirrorsEveryRun) {
  // The robot and the law are mirror-symmetric (x -> -x swaps the arms): the mirrored start (the
  // offset and the spin reversed) gives the mirrored run, arm 1 <-> arm 2.
  for (const double theta : {55.0, 65.0, 80.0}) {
    for (const double k_h : {3.0, 13.0}) {
      for (const double v_h : {0.1, 0.25}) {
        scenario::RunOptions options;
        options.rules.end_time = 4.0;
        direct::Setup s = direct::Setup::paper(theta, k_h, v_h);
        const scenario::RunSummary a = scenario::run_direct(s, options);
        s.initial.target_offset.x() = -s.initial.target_offset.x();
        s.initial.target_spin = -s.initial.target_spin;
        const scenario::RunSummary b = scenario::run_direct(s, options);
        const std::string at = "theta_h " + std::to_string(theta) + " K_h " + std::to_string(k_h) + " V_h " +
                               std::to_string(v_h);
        EXPECT_EQ(a.verdict.outcome, b.verdict.outcome) << at;
        EXPECT_EQ(a.impacts[0], b.impacts[1]) << at;
        EXPECT_EQ(a.impacts[1], b.impacts[0]) << at;
        EXPECT_NEAR(a.final_target_spin, -b.final_target_spin, 1e-6) << at;
        EXPECT_NEAR(a.final_base_spin, -b.final_base_spin, 1e-6) << at;
      }
    }
  }
}

TEST(MirrorSymmetry, TheEarlierSenseOfThetaHIsNotSymmetric) {
  // u_h = R(+theta_h) u_t for both arms: the mirrored start is not the mirrored run.
  int differ = 0;
  for (const double theta : {55.0, 65.0, 80.0}) {
    scenario::RunOptions options;
    options.rules.end_time = 4.0;
    direct::Setup s = direct::Setup::paper(theta, 7.0, 0.25);
    s.control.tracking.sense = controller::TrackingSense::same_rotation;
    const scenario::RunSummary a = scenario::run_direct(s, options);
    s.initial.target_offset.x() = -s.initial.target_offset.x();
    s.initial.target_spin = -s.initial.target_spin;
    const scenario::RunSummary b = scenario::run_direct(s, options);
    differ += std::abs(a.final_target_spin + b.final_target_spin) > 1e-3;
  }
  EXPECT_GT(differ, 0);
}
