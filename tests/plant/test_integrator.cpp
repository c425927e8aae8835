#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>

#include "integrator_fixtures.hpp"
#include "same_bits.hpp"

namespace dualcap::plant {
namespace {

using dualcap::testing::same_bits;
using testing::kStep;
using testing::run_steps;

const IntegratorMethod kMethods[] = {IntegratorMethod::cvode_adams, IntegratorMethod::cvode_bdf,
                                     IntegratorMethod::arkode_erk};

std::string method_name(IntegratorMethod m) {
  switch (m) {
    case IntegratorMethod::cvode_adams: return "cvode_adams";
    case IntegratorMethod::cvode_bdf: return "cvode_bdf";
    case IntegratorMethod::arkode_erk: return "arkode_erk";
  }
  return "unknown";
}

IntegratorSettings settings_for(IntegratorMethod m) {
  IntegratorSettings s;
  s.method = m;
  return s;
}

// Bitwise equality, so that -0.0 vs 0.0 or NaN payloads cannot hide behind operator==.
bool bit_identical(const PlantState& a, const PlantState& b) {
  return same_bits(a.q, b.q) && same_bits(a.qdot, b.qdot);
}

class EachMethod : public ::testing::TestWithParam<IntegratorMethod> {};

TEST_P(EachMethod, SnapshotRestoreIsBitExact) {
  const PlantParameters p = PlantParameters::paper();
  const PlantState start = testing::moving_start(p);
  const int half = 1000;  // 1 s of 1 ms steps

  PlantIntegrator a(p, settings_for(GetParam()));
  a.reset(0.0, start);
  ASSERT_TRUE(run_steps(a, 2 * half, true));

  PlantIntegrator b(p, settings_for(GetParam()));
  b.reset(0.0, start);
  ASSERT_TRUE(run_steps(b, half, true));
  const IntegratorSnapshot snap = b.snapshot();
  EXPECT_GT(snap.next_step_hint, 0.0);
  // Scramble: a different state, different inputs, a different step length.
  PlantState elsewhere = paper_initial_state(p, -1.0, 0.3);
  elsewhere.qdot[index::arm1] += 2.0;
  b.reset(5.0, elsewhere);
  PlantInputs wild;
  wild.joint_torque.setConstant(0.02);
  wild.tip_wrench[0].force = {1.0, -2.0};
  wild.target_wrench.moment = 0.01;
  b.set_inputs(wild);
  ASSERT_TRUE(b.advance(5.0137).ok);
  ASSERT_TRUE(b.advance(5.02).ok);
  b.restore(snap);
  EXPECT_EQ(b.time(), snap.time);
  ASSERT_TRUE(run_steps(b, half, true));

  EXPECT_EQ(a.time(), b.time());
  EXPECT_TRUE(bit_identical(a.state(), b.state()))
      << "max difference " << (a.state().q - b.state().q).cwiseAbs().maxCoeff();

  // A fresh instance restored from the snapshot continues the same way: no hidden state.
  PlantIntegrator c(p, settings_for(GetParam()));
  c.restore(snap);
  ASSERT_TRUE(run_steps(c, half, true));
  EXPECT_TRUE(bit_identical(a.state(), c.state()));
}

TEST_P(EachMethod, InstancesOnTwoThreadsMatchOneAlone) {
  const PlantParameters p = PlantParameters::paper();
  const PlantState start = testing::moving_start(p);
  const int steps = 1000;
  const auto run = [&](PlantState& out) {
    PlantIntegrator it(p, settings_for(GetParam()));
    it.reset(0.0, start);
    EXPECT_TRUE(run_steps(it, steps, true));
    out = it.state();
  };
  PlantState alone;
  run(alone);
  PlantState first;
  PlantState second;
  std::thread t1([&] { run(first); });
  std::thread t2([&] { run(second); });
  t1.join();
  t2.join();
  EXPECT_TRUE(bit_identical(alone, first));
  EXPECT_TRUE(bit_identical(alone, second));
}

TEST_P(EachMethod, TooFewInternalStepsFailsWithAMessage) {
  const PlantParameters p = PlantParameters::paper();
  IntegratorSettings s = settings_for(GetParam());
  s.max_internal_steps = 1;
  PlantIntegrator it(p, s);
  const PlantState start = testing::moving_start(p);
  it.reset(0.0, start);
  const AdvanceResult r = it.advance(1.0);  // a whole second cannot be one internal step
  EXPECT_FALSE(r.ok);
  EXPECT_FALSE(r.message.empty());
  EXPECT_NE(r.message.find("TOO_MUCH_WORK"), std::string::npos) << r.message;
  EXPECT_LT(r.reached_time, 1.0);
  EXPECT_EQ(it.time(), r.reached_time);
  EXPECT_TRUE(it.state().q.allFinite());
}

TEST_P(EachMethod, NonFiniteTorqueFailsWithoutCrashingAndTheInstanceRecovers) {
  const PlantParameters p = PlantParameters::paper();
  PlantIntegrator it(p, settings_for(GetParam()));
  const PlantState start = testing::moving_start(p);
  it.reset(0.0, start);
  PlantInputs bad;
  bad.joint_torque[2] = std::numeric_limits<double>::quiet_NaN();
  it.set_inputs(bad);
  const AdvanceResult r = it.advance(kStep);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("RHSFUNC"), std::string::npos) << r.message;
  EXPECT_EQ(r.reached_time, 0.0);
  EXPECT_TRUE(bit_identical(it.state(), start));  // nothing was integrated

  it.set_inputs(PlantInputs{});
  const AdvanceResult again = it.advance(kStep);
  EXPECT_TRUE(again.ok) << again.message;
  EXPECT_TRUE(again.message.empty());
  EXPECT_EQ(again.reached_time, kStep);
  EXPECT_GT(again.rhs_evaluations, 0);
}

TEST_P(EachMethod, AdvanceRejectsAnEndTimeNotAfterTheCurrentTime) {
  const PlantParameters p = PlantParameters::paper();
  PlantIntegrator it(p, settings_for(GetParam()));
  it.reset(1.0, paper_initial_state(p));
  const AdvanceResult r = it.advance(1.0);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("end_time"), std::string::npos);
  EXPECT_EQ(it.time(), 1.0);
}

bool same_kinematics(const RobotKinematics& a, const RobotKinematics& b) {
  bool same = same_bits(a.mass_matrix, b.mass_matrix) && same_bits(a.velocity_terms, b.velocity_terms);
  for (int k = 0; k < kArms; ++k) {
    const BodyState2& pa = a.tips[k].pose_twist;
    const BodyState2& pb = b.tips[k].pose_twist;
    same = same && same_bits(a.tips[k].jacobian, b.tips[k].jacobian) &&
           same_bits(a.tips[k].bias_acceleration, b.tips[k].bias_acceleration) &&
           same_bits(pa.position, pb.position) && same_bits(pa.velocity, pb.velocity) &&
           pa.angle == pb.angle && pa.angular_velocity == pb.angular_velocity;
    for (int i = 0; i <= kLinksPerArm; ++i) same = same && same_bits(a.joints[k][i], b.joints[k][i]);
  }
  for (int i = 0; i < 4; ++i) same = same && same_bits(a.base_corners[i], b.base_corners[i]);
  return same;
}

// kinematics() reuses the solver's last model evaluation when it was at state(): whatever the
// method, after reset, steps and restore it must be exactly the model evaluated afresh there.
TEST_P(EachMethod, KinematicsAreTheModelAtTheCurrentState) {
  const PlantParameters p = PlantParameters::paper();
  PlantIntegrator it(p, settings_for(GetParam()));
  const RobotModel& model = it.model();
  RobotKinematics fresh;
  int checks = 0;
  const auto check = [&](const PlantIntegrator& at) {
    const PlantState& s = at.state();
    model.evaluate(s.robot_q(), s.robot_qdot(), fresh);
    EXPECT_TRUE(same_kinematics(it.kinematics(), fresh)) << "t = " << at.time();
    ++checks;
  };
  it.reset(0.0, testing::moving_start(p));
  check(it);
  ASSERT_TRUE(run_steps(it, 20, true));
  const IntegratorSnapshot snap = it.snapshot();
  ASSERT_TRUE(run_steps(it, 30, true, check));
  it.restore(snap);  // back to an earlier state: the last evaluation is not at it any more
  check(it);
  PlantState spun = testing::moving_start(p);
  it.reset(0.5, spun);
  check(it);
  spun.qdot[index::base_theta] += 0.25;  // the same configuration, other rates
  it.reset(0.5, spun);
  check(it);
  EXPECT_EQ(checks, 34);
}

// Each advance reports the right-hand sides of its own interval, jacobian differencing included:
// at least the stages of one step, and for CVODE BDF one jacobian of 24 columns on top (the
// restart drops the old one). CVODE zeroes its jacobian count only inside the first evolve
// after a restart: a count taken before it and subtracted lost those 24 from the 2nd interval on.
TEST_P(EachMethod, EveryAdvanceCountsTheRightHandSidesOfItsOwnInterval) {
  const PlantParameters p = PlantParameters::paper();
  PlantIntegrator it(p, settings_for(GetParam()));
  it.reset(0.0, testing::moving_start(p));
  int advances = 0;
  EXPECT_TRUE(run_steps(it, 50, true, [&](const PlantIntegrator&, const AdvanceResult& r) {
    ++advances;
    EXPECT_GE(r.rhs_evaluations, GetParam() == IntegratorMethod::cvode_bdf ? 25 : 2) << "advance " << advances;
  }));
  EXPECT_EQ(advances, 50);
}

INSTANTIATE_TEST_SUITE_P(AllMethods, EachMethod, ::testing::ValuesIn(kMethods),
                         [](const auto& info) { return method_name(info.param); });

// Free flight of the target is exact for every method: constant velocity and spin.
// Right-hand sides per 1 ms interval of the paper's motion (moving_start, torques held over
// each step), after the first interval: the default table is first same as last, 4 per interval
// (3 stages and the restart's evaluation with the new inputs); the order-4 table takes 6
// (docs/INTEGRATOR.md).
double rhs_per_interval(int order) {
  const PlantParameters p = PlantParameters::paper();
  IntegratorSettings settings;
  settings.order = order;
  PlantIntegrator it(p, settings);
  it.reset(0.0, testing::moving_start(p));
  EXPECT_TRUE(testing::run_steps(it, 10, true));
  long evaluations = 0;
  const int steps = 500;
  EXPECT_TRUE(testing::run_steps(it, steps, true, [&](const PlantIntegrator&, const AdvanceResult& r) {
    evaluations += r.rhs_evaluations;
  }));
  return static_cast<double>(evaluations) / steps;
}

TEST(PlantIntegrator, DefaultErkTableTakesFourRightHandSidesPerInterval) {
  EXPECT_EQ(rhs_per_interval(0), 4.0);
  EXPECT_EQ(rhs_per_interval(4), 6.0);
}

TEST(PlantIntegrator, TargetFliesFreelyAndAcceleratesUnderItsWrench) {
  const PlantParameters p = PlantParameters::paper();
  PlantIntegrator it(p, IntegratorSettings{});
  PlantState s = paper_initial_state(p, 3.0);
  s.qdot[index::target_x] = 0.05;
  it.reset(0.0, s);
  PlantInputs in;
  in.target_wrench = {{0.0, 0.71}, 0.0};  // 0.2 m/s^2 upwards
  it.set_inputs(in);
  ASSERT_TRUE(it.advance(0.5).ok);
  const BodyState2 t = it.state().target();
  EXPECT_NEAR(t.position.x(), s.q[index::target_x] + 0.05 * 0.5, 1e-12);
  EXPECT_NEAR(t.position.y(), s.q[index::target_y] + 0.5 * 0.2 * 0.25, 1e-12);
  EXPECT_NEAR(t.velocity.y(), 0.1, 1e-12);
  EXPECT_NEAR(t.angle, 1.5, 1e-12);
  EXPECT_NEAR(t.angular_velocity, 3.0, 1e-15);
}

TEST(PlantIntegrator, AllMethodsAgreeToTheirTolerance) {
  const PlantParameters p = PlantParameters::paper();
  const PlantState start = testing::moving_start(p);
  const auto run = [&](IntegratorMethod m, double relative_tolerance) {
    IntegratorSettings s = settings_for(m);
    s.relative_tolerance = relative_tolerance;
    s.absolute_tolerance = 1e-2 * relative_tolerance;
    PlantIntegrator it(p, s);
    it.reset(0.0, start);
    EXPECT_TRUE(run_steps(it, 500, true));
    return it.state();
  };
  const auto difference = [](const PlantState& a, const PlantState& b) {
    return std::max((a.q - b.q).lpNorm<Eigen::Infinity>(),
                    (a.qdot - b.qdot).lpNorm<Eigen::Infinity>());
  };
  const PlantState erk = run(IntegratorMethod::arkode_erk, 1e-8);
  EXPECT_GT((erk.q - start.q).norm(), 1e-3);  // the robot has really moved
  for (const IntegratorMethod m : {IntegratorMethod::cvode_adams, IntegratorMethod::cvode_bdf}) {
    // CVODE restarts at order 1 every step, so its global error is about the sum of 500 local
    // errors of the tolerance (docs/INTEGRATOR.md); a factor 10 covers their propagation.
    const double loose = difference(run(m, 1e-8), erk);
    EXPECT_LT(loose, 10 * 500 * 1e-8) << method_name(m);
    // Converging on the same solution: 100 times the accuracy closes most of the gap.
    const double tight = difference(run(m, 1e-10), erk);
    EXPECT_LT(tight, 0.1 * loose) << method_name(m);
  }
}

TEST(PlantIntegrator, MovedInstanceKeepsIntegrating) {
  const PlantParameters p = PlantParameters::paper();
  PlantIntegrator a(p, IntegratorSettings{});
  a.reset(0.0, testing::moving_start(p));
  ASSERT_TRUE(run_steps(a, 10, true));
  PlantIntegrator b = std::move(a);
  ASSERT_TRUE(run_steps(b, 10, true));
  PlantIntegrator c(p, IntegratorSettings{});
  c = std::move(b);
  ASSERT_TRUE(run_steps(c, 10, true));
  EXPECT_NEAR(c.time(), 30 * kStep, 1e-15);

  PlantIntegrator ref(p, IntegratorSettings{});
  ref.reset(0.0, testing::moving_start(p));
  ASSERT_TRUE(run_steps(ref, 30, true));
  EXPECT_TRUE(bit_identical(ref.state(), c.state()));
}

TEST(IntegratorSettings, ValidateNamesTheBadField) {
  const auto expect_field = [](IntegratorSettings s, const std::string& field) {
    try {
      s.validate();
      ADD_FAILURE() << "accepted a bad " << field;
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()).rfind(field + " ", 0), 0u) << e.what();
    }
  };
  IntegratorSettings s;
  EXPECT_NO_THROW(s.validate());
  s.relative_tolerance = 0.0;
  expect_field(s, "relative_tolerance");
  s = {};
  s.absolute_tolerance = std::numeric_limits<double>::quiet_NaN();
  expect_field(s, "absolute_tolerance");
  s = {};
  s.max_internal_steps = 0;
  expect_field(s, "max_internal_steps");
  s = {};
  s.order = 7;  // ERKStep has no default table of order 7
  expect_field(s, "order");
  s.method = IntegratorMethod::cvode_bdf;
  expect_field(s, "order");  // BDF stops at 5
  s.method = IntegratorMethod::cvode_adams;
  EXPECT_NO_THROW(s.validate());
  s.method = static_cast<IntegratorMethod>(42);
  expect_field(s, "method");
  // The constructor validates too.
  IntegratorSettings bad;
  bad.relative_tolerance = -1.0;
  EXPECT_THROW(PlantIntegrator(PlantParameters::paper(), bad), std::invalid_argument);
  PlantParameters bad_plant = PlantParameters::paper();
  bad_plant.target.radius = 0.0;
  EXPECT_THROW(PlantIntegrator(bad_plant, IntegratorSettings{}), std::invalid_argument);
}

TEST(PlantIntegrator, ResetAndRestoreRejectNonFiniteStates) {
  const PlantParameters p = PlantParameters::paper();
  PlantIntegrator it(p, IntegratorSettings{});
  PlantState s = paper_initial_state(p);
  s.qdot[4] = std::numeric_limits<double>::infinity();
  try {
    it.reset(0.0, s);
    ADD_FAILURE() << "reset accepted an infinite rate";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("state.qdot[4]"), std::string::npos) << e.what();
  }
  IntegratorSnapshot snap;
  snap.state = paper_initial_state(p);
  snap.next_step_hint = -1.0;
  EXPECT_THROW(it.restore(snap), std::invalid_argument);
}

}  // namespace
}  // namespace dualcap::plant
