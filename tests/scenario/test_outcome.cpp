// The outcome rules (docs/MODEL.md §5) on crafted signal sequences.
#include <gtest/gtest.h>

#include <cmath>

#include "dualcap/scenario/outcome_monitor.hpp"
#include "dualcap/scenario/run_summarizer.hpp"

using namespace dualcap;
using namespace dualcap::scenario;

namespace {
OutcomeSignals safe_at(double t) {
  OutcomeSignals s;
  s.time = t;
  s.base_distance = 0.12;
  s.target.position = {0.0, 0.3365};
  s.elbow_angle = {-M_PI / 2, M_PI / 2};
  return s;
}

const OutcomeModel kPaperRobot = OutcomeModel::of(plant::PlantParameters::paper(), {});
OutcomeModel simultaneous_rule() {
  OutcomeModel m = kPaperRobot;
  m.grasp.rule = controller::CaptureRule::simultaneous_touch;
  return m;
}
}  // namespace

TEST(OutcomeRules, RejectsBadThresholds) {
  OutcomeRules r;
  r.end_time = -1;
  EXPECT_THROW(OutcomeMonitor(r, kPaperRobot), std::invalid_argument);
  r = {};
  r.singular_elbow_sine = 1.5;
  EXPECT_THROW(OutcomeMonitor(r, kPaperRobot), std::invalid_argument);
  r = {};
  r.reach_limit = NAN;
  EXPECT_THROW(OutcomeMonitor(r, kPaperRobot), std::invalid_argument);
}

TEST(OutcomeRules, OneHandInContactIsNotCapture) {
  OutcomeMonitor m(OutcomeRules{}, kPaperRobot);
  auto s = safe_at(1.0);
  s.in_contact = {true, false};
  EXPECT_EQ(m.update(s).outcome, Outcome::undecided);
  s.in_contact = {false, true};
  EXPECT_EQ(m.update(s).outcome, Outcome::undecided);
}

TEST(OutcomeRules, BothHandsInTheSameStepIsCaptureByTheEarlierRuleAndStaysDecided) {
  OutcomeMonitor m(OutcomeRules{}, simultaneous_rule());
  auto s = safe_at(4.2);
  s.in_contact = {true, true};
  EXPECT_EQ(m.update(s).outcome, Outcome::capture);
  EXPECT_EQ(m.verdict().reason_kind, Reason::simultaneous_touch);
  EXPECT_DOUBLE_EQ(m.verdict().time, 4.2);
  auto later = safe_at(5.0);
  later.base_distance = -0.01;  // whatever follows does not change a decided run
  EXPECT_EQ(m.update(later).outcome, Outcome::capture);
}

TEST(OutcomeRules, TouchingTheBaseBeforeCaptureIsBaseCollision) {
  OutcomeMonitor m(OutcomeRules{}, kPaperRobot);
  auto s = safe_at(2.0);
  s.base_distance = 1e-4;
  EXPECT_EQ(m.update(s).outcome, Outcome::undecided);
  s.time = 2.001;
  s.base_distance = 0.0;
  EXPECT_EQ(m.update(s).outcome, Outcome::base_collision);
  EXPECT_EQ(m.verdict().reason_kind, Reason::base_touched);
}

TEST(OutcomeRules, TargetBeyondReachIsEscape) {
  OutcomeMonitor m(OutcomeRules{}, kPaperRobot);
  auto s = safe_at(14.0);
  s.base.position = {0.1, -0.1};
  s.target.position = {0.1, 0.49};
  EXPECT_EQ(m.update(s).outcome, Outcome::undecided);  // 0.59 m
  s.target.position = {0.1, 0.51};                      // 0.61 m
  EXPECT_EQ(m.update(s).outcome, Outcome::escape);
  EXPECT_EQ(m.verdict().reason_kind, Reason::target_out_of_reach);
  EXPECT_NEAR(m.verdict().value, 0.61, 1e-12);
}

TEST(OutcomeRules, StraightElbowIsSingularEscapeNamingTheArm) {
  OutcomeMonitor m(OutcomeRules{}, kPaperRobot);
  auto s = safe_at(3.0);
  s.elbow_angle[1] = M_PI - 0.06;  // |sin| = 0.0600 > 0.05
  EXPECT_EQ(m.update(s).outcome, Outcome::undecided);
  s.elbow_angle[1] = M_PI - 0.04;
  EXPECT_EQ(m.update(s).outcome, Outcome::escape);
  EXPECT_EQ(m.verdict().reason_kind, Reason::arm_singular);
  EXPECT_EQ(m.verdict().arm, 2);
  EXPECT_NE(m.verdict().reason.find("arm 2 singular"), std::string::npos);
}

TEST(OutcomeRules, NoCaptureByTheEndTimeIsEscape) {
  OutcomeRules r;
  r.end_time = 10.0;
  OutcomeMonitor m(r, kPaperRobot);
  EXPECT_EQ(m.update(safe_at(9.999)).outcome, Outcome::undecided);
  EXPECT_EQ(m.update(safe_at(10.0)).outcome, Outcome::escape);
  EXPECT_EQ(m.verdict().reason_kind, Reason::end_time);
}

TEST(OutcomeRules, AHeldGraspIsCaptureOnlyAfterTheHoldTimeWithTheTargetAtRest) {
  OutcomeMonitor m(OutcomeRules{}, kPaperRobot);
  auto s = safe_at(1.0);
  s.in_contact = {true, true};
  s.target.angular_velocity = 0.5;  // still spinning on the hands
  for (int n = 0; n <= 400; ++n) {
    s.time = 1.0 + n * 1e-3;
    ASSERT_EQ(m.update(s).outcome, Outcome::undecided) << s.time;
  }
  s.target.angular_velocity = 0.05;  // braked: at rest on the robot, long since held
  s.time += 1e-3;
  EXPECT_EQ(m.update(s).outcome, Outcome::capture);
  EXPECT_EQ(m.verdict().reason_kind, Reason::grasp_held);
  EXPECT_NEAR(m.verdict().value, 0.401, 1e-9);  // held for, from t = 1.0
}

TEST(OutcomeRules, ABounceOnBothHandsIsNoCapture) {
  // Both hands touch for 0.1 s, shorter than any single impact lasts at most: then free.
  OutcomeMonitor m(OutcomeRules{}, kPaperRobot);
  for (int n = 0; n < 100; ++n) {
    auto s = safe_at(0.2 + n * 1e-3);
    s.in_contact = {true, true};
    EXPECT_EQ(m.update(s).outcome, Outcome::undecided);
  }
  EXPECT_EQ(m.update(safe_at(0.3)).outcome, Outcome::undecided);
  // A second grasp measures its own hold time.
  for (int n = 0; n < 250; ++n) {
    auto s = safe_at(0.5 + n * 1e-3);
    s.in_contact = {true, true};
    ASSERT_EQ(m.update(s).outcome, Outcome::undecided) << n;
  }
  auto s = safe_at(0.75);
  s.in_contact = {true, true};
  EXPECT_EQ(m.update(s).outcome, Outcome::capture);
}

TEST(OutcomeRules, ATrackingArmWhoseConfluencePointIsBeyondItsReachIsEscape) {
  // Arm 1's shoulder is at (-0.16, 0.11) of the base; its reach L1 + L2 + L3 = 0.4439 m.
  OutcomeMonitor m(OutcomeRules{}, kPaperRobot);
  auto s = safe_at(6.0);
  s.tracking_arm = 0;
  s.confluence_point = {-0.16, 0.11 + 0.44};
  EXPECT_EQ(m.update(s).outcome, Outcome::undecided);
  s.confluence_point = {-0.16, 0.11 + 0.45};
  EXPECT_EQ(m.update(s).outcome, Outcome::escape);
  EXPECT_EQ(m.verdict().reason_kind, Reason::arm_cannot_reach);
  EXPECT_EQ(m.verdict().arm, 1);
  // The base frame turns the shoulder with it.
  OutcomeMonitor turned(OutcomeRules{}, kPaperRobot);
  auto t = safe_at(6.0);
  t.tracking_arm = 1;  // arm 2's shoulder (0.16, 0.11) turned by 90 deg: (-0.11, 0.16)
  t.base.angle = M_PI / 2;
  t.confluence_point = {-0.11, 0.16 + 0.44};
  EXPECT_EQ(turned.update(t).outcome, Outcome::undecided);
  t.confluence_point = {-0.11 - 0.45, 0.16};
  EXPECT_EQ(turned.update(t).outcome, Outcome::escape);
  EXPECT_EQ(turned.verdict().arm, 2);
}

TEST(OutcomeRules, ReasonsRoundTripThroughTheirNames) {
  for (const Reason r : {Reason::grasp_held, Reason::simultaneous_touch, Reason::base_touched, Reason::arm_cannot_reach,
                         Reason::arm_singular, Reason::target_out_of_reach, Reason::end_time}) {
    EXPECT_EQ(parse_reason(to_string(r)), r);
  }
  EXPECT_EQ(parse_reason("out of reach"), Reason::none);
}

TEST(RunSummary, TracksImpactsSpinsAndPeakForce) {
  RunSummarizer sum(OutcomeRules{}, simultaneous_rule());
  RunSignals s;
  s.outcome = safe_at(0.0);
  s.target_spin = 3.0;
  sum.update(s);
  s.outcome.time = 1.0;
  s.normal_force = {12.5, 3.0};
  s.impacts = {1, 0};
  s.target_spin = 2.0;
  s.base_spin = -0.1;
  sum.update(s);
  s.outcome.time = 2.0;
  s.normal_force = {0.0, 0.0};
  s.outcome.in_contact = {true, true};
  s.impacts = {2, 1};
  EXPECT_TRUE(sum.update(s));
  const RunSummary& r = sum.finish();
  EXPECT_EQ(r.verdict.outcome, Outcome::capture);
  EXPECT_EQ(r.impacts, (std::array<int, 2>{2, 1}));
  EXPECT_DOUBLE_EQ(r.max_normal_force, 12.5);
  EXPECT_DOUBLE_EQ(r.initial_target_spin, 3.0);
  EXPECT_DOUBLE_EQ(r.final_target_spin, 2.0);
  EXPECT_EQ(r.steps, 3);
  const std::string json = to_json(r);
  EXPECT_NE(json.find("\"outcome\": \"capture\""), std::string::npos);
  EXPECT_NE(json.find("\"capture_time\": 2"), std::string::npos);
  EXPECT_NE(json.find("\"impacts\": [2, 1]"), std::string::npos);
}

TEST(RunSummary, UndecidedRunIsClosedAsEscapeWithNullCaptureTime) {
  RunSummarizer sum(OutcomeRules{}, simultaneous_rule());
  RunSignals s;
  s.outcome = safe_at(0.5);
  sum.update(s);
  const RunSummary& r = sum.finish();
  EXPECT_EQ(r.verdict.outcome, Outcome::escape);
  EXPECT_NE(to_json(r).find("\"capture_time\": null"), std::string::npos);
}
