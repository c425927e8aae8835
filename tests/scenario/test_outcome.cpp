// The outcome rules (docs/MODEL.md §5) on crafted signal sequences.
#include <gtest/gtest.h>

#include <cmath>

#include "dualcap/scenario/outcome.hpp"
#include "dualcap/scenario/run_summary.hpp"

using namespace dualcap;
using namespace dualcap::scenario;

namespace {
OutcomeSignals safe_at(double t) {
  OutcomeSignals s;
  s.time = t;
  s.base_distance = 0.12;
  s.target_position = {0.0, 0.3365};
  s.elbow_angle = {-M_PI / 2, M_PI / 2};
  return s;
}
}  // namespace

TEST(OutcomeRules, RejectsBadThresholds) {
  OutcomeRules r;
  r.end_time = -1;
  EXPECT_THROW(OutcomeMonitor{r}, std::invalid_argument);
  r = {};
  r.singular_elbow_sine = 1.5;
  EXPECT_THROW(OutcomeMonitor{r}, std::invalid_argument);
  r = {};
  r.reach_limit = NAN;
  EXPECT_THROW(OutcomeMonitor{r}, std::invalid_argument);
}

TEST(OutcomeRules, OneHandInContactIsNotCapture) {
  OutcomeMonitor m{OutcomeRules{}};
  auto s = safe_at(1.0);
  s.in_contact = {true, false};
  EXPECT_EQ(m.update(s).outcome, Outcome::undecided);
  s.in_contact = {false, true};
  EXPECT_EQ(m.update(s).outcome, Outcome::undecided);
}

TEST(OutcomeRules, BothHandsInTheSameStepIsCaptureAndStaysDecided) {
  OutcomeMonitor m{OutcomeRules{}};
  auto s = safe_at(4.2);
  s.in_contact = {true, true};
  EXPECT_EQ(m.update(s).outcome, Outcome::capture);
  EXPECT_DOUBLE_EQ(m.verdict().time, 4.2);
  auto later = safe_at(5.0);
  later.base_distance = -0.01;  // whatever follows does not change a decided run
  EXPECT_EQ(m.update(later).outcome, Outcome::capture);
}

TEST(OutcomeRules, TouchingTheBaseBeforeCaptureIsBaseCollision) {
  OutcomeMonitor m{OutcomeRules{}};
  auto s = safe_at(2.0);
  s.base_distance = 1e-4;
  EXPECT_EQ(m.update(s).outcome, Outcome::undecided);
  s.time = 2.001;
  s.base_distance = 0.0;
  EXPECT_EQ(m.update(s).outcome, Outcome::base_collision);
  EXPECT_NE(m.verdict().reason.find("base"), std::string::npos);
}

TEST(OutcomeRules, TargetBeyondReachIsEscape) {
  OutcomeMonitor m{OutcomeRules{}};
  auto s = safe_at(14.0);
  s.base_position = {0.1, -0.1};
  s.target_position = {0.1, 0.49};
  EXPECT_EQ(m.update(s).outcome, Outcome::undecided);  // 0.59 m
  s.target_position = {0.1, 0.51};                      // 0.61 m
  EXPECT_EQ(m.update(s).outcome, Outcome::escape);
  EXPECT_NE(m.verdict().reason.find("reach"), std::string::npos);
}

TEST(OutcomeRules, StraightElbowIsSingularEscapeNamingTheArm) {
  OutcomeMonitor m{OutcomeRules{}};
  auto s = safe_at(3.0);
  s.elbow_angle[1] = M_PI - 0.06;  // |sin| = 0.0600 > 0.05
  EXPECT_EQ(m.update(s).outcome, Outcome::undecided);
  s.elbow_angle[1] = M_PI - 0.04;
  EXPECT_EQ(m.update(s).outcome, Outcome::escape);
  EXPECT_NE(m.verdict().reason.find("arm 2 singular"), std::string::npos);
}

TEST(OutcomeRules, NoCaptureByTheEndTimeIsEscape) {
  OutcomeRules r;
  r.end_time = 10.0;
  OutcomeMonitor m{r};
  EXPECT_EQ(m.update(safe_at(9.999)).outcome, Outcome::undecided);
  EXPECT_EQ(m.update(safe_at(10.0)).outcome, Outcome::escape);
  EXPECT_NE(m.verdict().reason.find("no capture"), std::string::npos);
}

TEST(RunSummary, TracksImpactsSpinsAndPeakForce) {
  RunSummarizer sum{OutcomeRules{}};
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
  RunSummarizer sum{OutcomeRules{}};
  RunSignals s;
  s.outcome = safe_at(0.5);
  sum.update(s);
  const RunSummary& r = sum.finish();
  EXPECT_EQ(r.verdict.outcome, Outcome::escape);
  EXPECT_NE(to_json(r).find("\"capture_time\": null"), std::string::npos);
}
