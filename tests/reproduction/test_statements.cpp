// The paper's statements and the rule behind each verdict, on crafted sweep results: every
// verdict a rule can give is reached, so a changed rule changes a test.
#include <gtest/gtest.h>

#include <string>

#include "crafted_runs.hpp"
#include "dualcap/reproduction/statements.hpp"

using namespace dualcap;
using namespace dualcap::reproduction;
using scenario::Outcome;

namespace {

using crafted::run;

const Finding& finding(const std::vector<Finding>& findings, const std::string& key) {
  for (const Finding& f : findings) {
    if (f.key == key) return f;
  }
  throw std::runtime_error("no finding " + key);
}

Verdict verdict_of(const SweepResults& s, const std::string& key) { return finding(evaluate_statements(s), key).verdict; }

// n runs of one outcome at (theta, k, v).
void add(SweepResults& s, int n, double theta, double k, double v, Outcome outcome) {
  for (int i = 0; i < n; ++i) s.runs.push_back(run(theta, k, v, outcome));
}

}  // namespace

TEST(Statements, CaseOneNeedsAnEscapeByAnArmAtAboutFourteenSeconds) {
  SweepResults s;
  s.runs.push_back(run(80, 13, 0.1, Outcome::escape, 13.0, {5, 4}, scenario::Reason::arm_singular));
  EXPECT_EQ(verdict_of(s, "Case 1"), Verdict::reproduced);
  s.runs[0].reason_kind = scenario::Reason::end_time;
  s.runs[0].decided_time = 30.0;
  EXPECT_EQ(verdict_of(s, "Case 1"), Verdict::partly);
  s.runs[0].outcome = Outcome::capture;
  EXPECT_EQ(verdict_of(s, "Case 1"), Verdict::not_reproduced);
  s.runs[0].failed = true;
  EXPECT_EQ(verdict_of(s, "Case 1"), Verdict::not_reproduced);
  s.runs[0].speed_ratio = 11;  // the case's point is not in the sweep
  EXPECT_EQ(verdict_of(s, "Case 1"), Verdict::not_evaluated);
}

TEST(Statements, CaseThreeNeedsACaptureAtAboutFourSeconds) {
  SweepResults s;
  s.runs.push_back(run(65, 7, 0.25, Outcome::capture, 4.2));
  EXPECT_EQ(verdict_of(s, "Case 3"), Verdict::reproduced);
  s.runs[0].decided_time = 0.183;  // the first contact
  EXPECT_EQ(verdict_of(s, "Case 3"), Verdict::partly);
  s.runs[0].outcome = Outcome::escape;
  EXPECT_EQ(verdict_of(s, "Case 3"), Verdict::not_reproduced);
  SweepResults two;
  two.runs.push_back(run(75, 1, 0.05, Outcome::base_collision, 9.0));
  EXPECT_EQ(verdict_of(two, "Case 2"), Verdict::reproduced);
  two.runs[0].outcome = Outcome::escape;
  EXPECT_EQ(verdict_of(two, "Case 2"), Verdict::not_reproduced);
}

TEST(Statements, CapturesIncreasingWithApproachSpeed) {
  const auto sweep_with = [](int a, int b, int c) {
    SweepResults s;
    add(s, a, 65, 7, 0.05, Outcome::capture);
    add(s, b, 65, 7, 0.10, Outcome::capture);
    add(s, c, 65, 7, 0.15, Outcome::capture);
    add(s, 5, 65, 7, 0.05, Outcome::escape);
    return s;
  };
  EXPECT_EQ(verdict_of(sweep_with(1, 2, 3), "green ↑ with V_h"), Verdict::reproduced);
  EXPECT_EQ(verdict_of(sweep_with(1, 1, 3), "green ↑ with V_h"), Verdict::reproduced);  // non-decreasing
  EXPECT_EQ(verdict_of(sweep_with(1, 4, 3), "green ↑ with V_h"), Verdict::partly);
  EXPECT_EQ(verdict_of(sweep_with(3, 2, 1), "green ↑ with V_h"), Verdict::not_reproduced);
  EXPECT_EQ(verdict_of(sweep_with(2, 2, 2), "green ↑ with V_h"), Verdict::not_reproduced);
  SweepResults one_speed;
  add(one_speed, 3, 65, 7, 0.05, Outcome::capture);
  EXPECT_EQ(verdict_of(one_speed, "green ↑ with V_h"), Verdict::not_evaluated);
}

TEST(Statements, BaseCollisionsAtSmallSpeedRatioAndWithSpeed) {
  const auto sweep_with = [](std::array<int, 6> collisions_per_k) {
    SweepResults s;
    for (int i = 0; i < 6; ++i) {
      add(s, 1, 65, 1 + 2 * i, i < 3 ? 0.05 : 0.10, Outcome::capture);
      add(s, collisions_per_k[i], 65, 1 + 2 * i, i < 3 ? 0.05 : 0.10, Outcome::base_collision);
    }
    return s;
  };
  // K_h = 1, 3 are the smallest third of six values.
  EXPECT_EQ(verdict_of(sweep_with({4, 2, 1, 1, 0, 0}), "red at small K_h"), Verdict::reproduced);
  EXPECT_EQ(verdict_of(sweep_with({2, 1, 3, 1, 0, 0}), "red at small K_h"), Verdict::partly);  // 3/7 below 1/2, above 1/3
  EXPECT_EQ(verdict_of(sweep_with({0, 1, 2, 2, 2, 2}), "red at small K_h"), Verdict::not_reproduced);
  EXPECT_EQ(verdict_of(sweep_with({0, 0, 0, 0, 0, 0}), "red at small K_h"), Verdict::not_reproduced);
  // The same sweeps by V_h: collisions at 0.05 (first three K_h) against 0.10 (last three).
  EXPECT_EQ(verdict_of(sweep_with({0, 1, 0, 2, 2, 2}), "red ↑ with V_h"), Verdict::reproduced);
  EXPECT_EQ(verdict_of(sweep_with({4, 2, 1, 1, 0, 0}), "red ↑ with V_h"), Verdict::not_reproduced);
  EXPECT_EQ(verdict_of(sweep_with({0, 0, 0, 0, 0, 0}), "red ↑ with V_h"), Verdict::not_reproduced);
}

TEST(Statements, TrackingAngleSixtyFiveAndBelowNinety) {
  const auto sweep_with = [](int at90, int at65, int at50) {
    SweepResults s;
    add(s, at90, 90, 7, 0.1, Outcome::capture);
    add(s, at65, 65, 7, 0.1, Outcome::capture);
    add(s, at50, 50, 7, 0.1, Outcome::capture);
    add(s, 1, 90, 7, 0.1, Outcome::escape);
    return s;
  };
  EXPECT_EQ(verdict_of(sweep_with(1, 5, 3), "most green at 65°"), Verdict::reproduced);
  EXPECT_EQ(verdict_of(sweep_with(1, 5, 5), "most green at 65°"), Verdict::partly);
  EXPECT_EQ(verdict_of(sweep_with(1, 4, 5), "most green at 65°"), Verdict::not_reproduced);
  EXPECT_EQ(verdict_of(sweep_with(1, 5, 3), "θ_h < 90° helps"), Verdict::reproduced);
  EXPECT_EQ(verdict_of(sweep_with(4, 5, 3), "θ_h < 90° helps"), Verdict::not_reproduced);  // mean 4 = 4
}

TEST(Statements, RepeatedImpactsAndTheTallies) {
  SweepResults s;
  s.runs.push_back(run(65, 7, 0.1, Outcome::capture, 0.4, {1, 1}));
  s.runs.push_back(run(65, 7, 0.1, Outcome::capture, 0.4, {1, 1}));
  s.runs.push_back(run(65, 9, 0.2, Outcome::capture, 3.0, {3, 2}));
  s.runs.push_back(run(80, 9, 0.2, Outcome::escape, 30.0, {2, 1}, scenario::Reason::end_time));
  s.runs.push_back(run(80, 9, 0.2, Outcome::escape, 12.0, {2, 1}, scenario::Reason::arm_singular));
  s.runs.push_back(run(80, 9, 0.2, Outcome::escape, 9.0, {2, 1}, scenario::Reason::target_out_of_reach));
  s.runs.push_back(run(80, 9, 0.2, Outcome::escape, 7.0, {2, 1}, scenario::Reason::arm_cannot_reach));
  RunResult failed;
  failed.failed = true;
  failed.tracking_angle_deg = 80;
  s.runs.push_back(failed);
  const Tallies t = tally(s);
  EXPECT_EQ(t.total.capture, 3);
  EXPECT_EQ(t.total.escape, 4);
  EXPECT_EQ(t.total.escapes_by_end_time, 1);
  EXPECT_EQ(t.total.escapes_out_of_reach, 1);
  EXPECT_EQ(t.total.escapes_singular, 1);
  EXPECT_EQ(t.total.escapes_cannot_reach, 1);
  EXPECT_EQ(t.total.failed, 1);
  EXPECT_EQ(t.total.runs(), 8);
  EXPECT_EQ(t.total.first_contact_captures, 2);
  EXPECT_EQ(t.by_tracking_angle.at(65.0).capture, 3);
  EXPECT_EQ(t.by_approach_speed.at(0.2).escape, 4);
  EXPECT_EQ(t.by_speed_ratio.at(9.0).runs(), 5);
  EXPECT_EQ(verdict_of(s, "repeated impacts"), Verdict::partly);  // 1 of 3
  s.runs[0].impacts = {2, 1};
  EXPECT_EQ(verdict_of(s, "repeated impacts"), Verdict::reproduced);  // 2 of 3
  s.runs[0].impacts = s.runs[2].impacts = {1, 1};
  EXPECT_EQ(verdict_of(s, "repeated impacts"), Verdict::not_reproduced);
  EXPECT_NE(finding(evaluate_statements(s), "repeated impacts").ours.find("0 of 3 captures"), std::string::npos);
}
