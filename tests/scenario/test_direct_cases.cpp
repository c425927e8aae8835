// Closed-loop runs of the paper's cases on the in-process path (plant + contact + controller).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "dualcap/plant/robot_model.hpp"
#include "dualcap/scenario/direct_run.hpp"

using namespace dualcap;
using namespace dualcap::scenario;

namespace {
struct Totals {
  Vec2 linear;
  double angular;
};
Totals total_momentum(const plant::RobotModel& model, const plant::PlantState& x) {
  const plant::Momentum r = model.momentum(x.robot_q(), x.robot_qdot());
  const plant::Momentum t = plant::target_momentum(model.parameters().target, x.target());
  return {r.linear + t.linear, r.angular + t.angular};
}
}  // namespace

TEST(DirectCase3, ImpactsOnBothArmsReduceTheSpin) {
  // Run on past the outcome: the friction of the impacts is what brakes the spin.
  const direct::Setup scenario = direct::Setup::paper(65.0, 7.0, 0.25);
  RunOptions options;
  options.rules.end_time = 2.0;
  options.stop_when_decided = false;
  const RunSummary r = run_direct(scenario, options);
  EXPECT_GE(r.impacts[0], 1);
  EXPECT_GE(r.impacts[1], 1);
  EXPECT_DOUBLE_EQ(r.initial_target_spin, 3.0);
  EXPECT_LT(std::abs(r.final_target_spin), 3.0 * 0.9);
  EXPECT_GT(r.max_normal_force, 0.0);
}

TEST(DirectCase3, FirstContactComesWhenTheGapIsClosedAtVh) {
  // docs/MODEL.md §2: hand 2's gap of 0.0452 m less the start's offset, closed at 0.25 m/s.
  const direct::Setup scenario = direct::Setup::paper(65.0, 7.0, 0.25);
  RunOptions options;
  options.rules.end_time = 0.5;
  double first_contact = -1.0;
  run_direct(scenario, options, [&](const CapturePoint& p) {
    if (first_contact < 0 && (p.signals.outcome.in_contact[0] || p.signals.outcome.in_contact[1])) {
      first_contact = p.signals.outcome.time;
    }
  });
  EXPECT_NEAR(first_contact, (0.0452 - plant::kReadingTargetOffsetX) / 0.25, 0.01);
}

TEST(DirectCase3, ContactForcesAreInternalSoTotalMomentumIsConserved) {
  // Contact wrenches are equal and opposite and held over each step, and joint torques are
  // internal: total linear momentum of robot + target stays constant through every impact.
  // The moment arms move within a step, so angular momentum is conserved to O(h) only.
  const direct::Setup scenario = direct::Setup::paper(65.0, 7.0, 0.25);
  const plant::RobotModel model(scenario.plant);
  RunOptions options;
  options.rules.end_time = 3.0;
  options.stop_when_decided = false;
  bool first = true;
  Totals start{};
  double max_linear = 0.0, max_angular = 0.0;
  int contact_steps = 0;
  run_direct(scenario, options, [&](const CapturePoint& p) {
    const Totals m = total_momentum(model, p.state);
    if (first) {
      start = m;
      first = false;
    }
    max_linear = std::max(max_linear, (m.linear - start.linear).norm());
    max_angular = std::max(max_angular, std::abs(m.angular - start.angular));
    contact_steps += p.signals.outcome.in_contact[0] || p.signals.outcome.in_contact[1];
  });
  ASSERT_GT(contact_steps, 10);
  const double target_scale = 3.55 * 0.25;  // kg m/s: momentum the impacts exchange
  EXPECT_LT(max_linear, 1e-9 * target_scale);
  const double spin_scale = 0.003583 * 3.0;  // kg m^2/s: the target's initial spin momentum
  EXPECT_LT(max_angular, 2e-2 * spin_scale);
}

TEST(DirectCase3, ASignalThatIsNotFiniteEndsTheRunNamingItAndTheTime) {
  // The summarizer does not check its signals again: the run loop checks every channel of
  // every sample before the capture monitor sees it.
  direct::Setup scenario = direct::Setup::paper(65.0, 7.0, 0.25);
  scenario.initial.target_velocity = {1e200, 0.0};
  // The order-4 table integrates this start and a channel overflows; the default
  // Bogacki-Shampine refuses it at t = 0 (test_run_checks.cpp), before any channel can.
  scenario.integrator.order = 4;
  RunOptions options;
  options.rules.end_time = 1.0;
  try {
    (void)run_direct(scenario, options);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("\" is inf at t = "), std::string::npos) << what;
    EXPECT_NE(what.find("the run is stopped there"), std::string::npos) << what;
  }
}
