// DualArmPlant at FMU level against the plant library for the same inputs, and against
// independent geometry and conservation laws.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dualcap/plant/integrator.hpp"
#include "dualcap/plant/robot_model.hpp"
#include "dualcap/plant/state.hpp"
#include "importer.hpp"

namespace dualcap::test {
namespace {

using namespace dualcap::plant;
const std::array<double, 6> kTorque{0.02, -0.015, 0.005, -0.01, 0.02, -0.004};

std::string arm_name(int k, const char* what, int j) {
  std::string s = "arm" + std::to_string(k + 1);
  s.append(".").append(what).append("[").append(std::to_string(j + 1)).append("]");
  return s;
}

void set_torques(Slave& s) {
  for (int k = 0; k < 2; ++k) {
    for (int j = 0; j < 3; ++j) ASSERT_EQ(s.set(arm_name(k, "tau", j), kTorque[3 * k + j]), fmi2OK);
  }
}

// Tip-sphere centres from the joint outputs by docs/MODEL.md §2, independently of the library:
// link j of an arm points at 90 deg + theta_b + sum_{i<=j} phi_i.
std::array<Vec2, 2> tips_from_joints(const Slave& s) {
  const PlantParameters p = PlantParameters::paper();
  const double th = s.real("base.theta");
  const Vec2 base(s.real("base.x"), s.real("base.y"));
  std::array<Vec2, 2> tips;
  for (int k = 0; k < 2; ++k) {
    const Vec2 sh = p.arms[k].shoulder;
    Vec2 tip = base + Vec2(std::cos(th) * sh.x() - std::sin(th) * sh.y(), std::sin(th) * sh.x() + std::cos(th) * sh.y());
    double angle = std::numbers::pi / 2 + th;
    for (int j = 0; j < 3; ++j) {
      angle += s.real(arm_name(k, "q", j));
      tip += p.arms[k].links[j].length * Vec2(std::cos(angle), std::sin(angle));
    }
    tips[k] = tip;
  }
  return tips;
}

TEST(PlantFmu, MatchesTheLibraryWithConstantTorques) {
  const LoadedFmu fmu(DUALCAP_PLANT_FMU);
  Slave s(fmu, "plant");
  ASSERT_EQ(s.setup(), fmi2OK);
  ASSERT_EQ(s.enter_init(), fmi2OK);
  set_torques(s);
  ASSERT_EQ(s.set("init.target.dx", 0.0), fmi2OK);  // Table 2's midpoint, as paper_initial_state
  ASSERT_EQ(s.exit_init(), fmi2OK);

  const PlantParameters params = PlantParameters::paper();
  PlantIntegrator lib(params, IntegratorSettings{});
  lib.reset(0.0, paper_initial_state(params, 3.0, 0.25));
  PlantInputs in;
  for (int i = 0; i < 6; ++i) in.joint_torque[i] = kTorque[i];
  lib.set_inputs(in);

  double max_diff = 0.0;
  for (int k = 0; k < 300; ++k) {
    ASSERT_EQ(s.step(k * kStep, kStep), fmi2OK);
    ASSERT_TRUE(lib.advance(k * kStep + kStep).ok);
    const PlantState& x = lib.state();
    max_diff = std::max({max_diff, std::abs(s.real("base.x") - x.q[index::base_x]),
                         std::abs(s.real("arm2.qd[3]") - x.qdot[index::arm2 + 2])});
    if (k % 50 != 49) continue;
    EXPECT_EQ(s.real("base.x"), x.q[index::base_x]);
    EXPECT_EQ(s.real("base.y"), x.q[index::base_y]);
    EXPECT_EQ(s.real("base.theta"), x.q[index::base_theta]);
    EXPECT_EQ(s.real("base.omega"), x.qdot[index::base_theta]);
    for (int a = 0; a < 2; ++a) {
      for (int j = 0; j < 3; ++j) {
        EXPECT_EQ(s.real(arm_name(a, "q", j)), x.q[index::arm(a) + j]);
        EXPECT_EQ(s.real(arm_name(a, "qd", j)), x.qdot[index::arm(a) + j]);
      }
    }
    EXPECT_EQ(s.real("target.x"), x.q[index::target_x]);
    EXPECT_EQ(s.real("target.theta"), x.q[index::target_theta]);
    RobotKinematics kin;
    lib.model().evaluate(x.robot_q(), x.robot_qdot(), kin);
    for (int t = 0; t < 2; ++t) {
      const std::string tip = "tip" + std::to_string(t + 1);
      EXPECT_EQ(s.real(tip + ".x"), kin.tips[t].pose_twist.position.x());
      EXPECT_EQ(s.real(tip + ".vy"), kin.tips[t].pose_twist.velocity.y());
      EXPECT_EQ(s.real(tip + ".omega"), kin.tips[t].pose_twist.angular_velocity);
    }
    EXPECT_EQ(s.real("robot.energy"), lib.model().kinetic_energy(kin, x.robot_qdot()));
  }
  EXPECT_EQ(max_diff, 0.0);
}

TEST(PlantFmu, InitialStateIsTable2) {
  const LoadedFmu fmu(DUALCAP_PLANT_FMU);
  Slave s(fmu, "plant");
  ASSERT_EQ(s.setup(), fmi2OK);
  ASSERT_EQ(s.enter_init(), fmi2OK);
  ASSERT_EQ(s.set("init.approach_speed", 0.0), fmi2OK);
  // docs/MODEL.md §2: tips at (-+0.2452, 0.3365), the target between them spinning at 3 rad/s.
  EXPECT_NEAR(s.real("tip1.x"), -0.2452, 1e-4);
  EXPECT_NEAR(s.real("tip1.y"), 0.3365, 1e-4);
  EXPECT_NEAR(s.real("tip2.x"), 0.2452, 1e-4);
  EXPECT_NEAR(s.real("target.y"), 0.3365, 1e-4);
  EXPECT_EQ(s.real("target.omega"), 3.0);
  EXPECT_NEAR(s.real("arm1.q[1]"), 78.0 * std::numbers::pi / 180.0, 1e-15);
  EXPECT_NEAR(s.real("tip2.theta"), std::numbers::pi, 1e-12);  // hands face each other
  // Approach: hand 1 at +V_h, hand 2 at -V_h along x, zero robot momentum.
  ASSERT_EQ(s.set("init.approach_speed", 0.1), fmi2OK);
  EXPECT_NEAR(s.real("tip1.vx"), 0.1, 1e-12);
  EXPECT_NEAR(s.real("tip2.vx"), -0.1, 1e-12);
  EXPECT_NEAR(s.real("tip1.vy"), 0.0, 1e-12);
  EXPECT_NEAR(s.real("tip1.omega"), 0.0, 1e-12);
  EXPECT_NEAR(s.real("robot.px"), 0.0, 1e-12);
  EXPECT_NEAR(s.real("robot.L"), 0.0, 1e-12);
  ASSERT_EQ(s.exit_init(), fmi2OK);
  EXPECT_NEAR(s.real("tip1.vx"), 0.1, 1e-12);
}

TEST(PlantFmu, TipOutputsFollowTheJointOutputs) {
  const LoadedFmu fmu(DUALCAP_PLANT_FMU);
  Slave s(fmu, "plant");
  ASSERT_EQ(s.setup(), fmi2OK);
  ASSERT_EQ(s.enter_init(), fmi2OK);
  set_torques(s);
  ASSERT_EQ(s.exit_init(), fmi2OK);
  for (int k = 0; k < 400; ++k) {
    ASSERT_EQ(s.step(k * kStep, kStep), fmi2OK);
    if (k % 100 != 99) continue;
    const auto tips = tips_from_joints(s);
    EXPECT_NEAR(s.real("tip1.x"), tips[0].x(), 1e-12);
    EXPECT_NEAR(s.real("tip1.y"), tips[0].y(), 1e-12);
    EXPECT_NEAR(s.real("tip2.x"), tips[1].x(), 1e-12);
    EXPECT_NEAR(s.real("tip2.y"), tips[1].y(), 1e-12);
  }
}

TEST(PlantFmu, JointTorquesConserveMomentumAndTheTargetFloatsFree) {
  const LoadedFmu fmu(DUALCAP_PLANT_FMU);
  Slave s(fmu, "plant");
  ASSERT_EQ(s.setup(), fmi2OK);
  ASSERT_EQ(s.enter_init(), fmi2OK);
  ASSERT_EQ(s.set("init.target.vx", 0.03), fmi2OK);
  set_torques(s);
  ASSERT_EQ(s.exit_init(), fmi2OK);
  const double px0 = s.real("robot.px"), py0 = s.real("robot.py"), l0 = s.real("robot.L");
  const double x0 = s.real("target.x"), th0 = s.real("target.theta");
  const int n = 500;
  for (int k = 0; k < n; ++k) ASSERT_EQ(s.step(k * kStep, kStep), fmi2OK);
  // Internal torques: the robot's momentum is constant.
  EXPECT_NEAR(s.real("robot.px"), px0, 1e-9);
  EXPECT_NEAR(s.real("robot.py"), py0, 1e-9);
  EXPECT_NEAR(s.real("robot.L"), l0, 1e-9);
  // The target: uniform motion and spin.
  const double t = n * kStep;
  EXPECT_NEAR(s.real("target.x"), x0 + 0.03 * t, 1e-10);
  EXPECT_NEAR(s.real("target.theta"), th0 + 3.0 * t, 1e-10);
  EXPECT_NEAR(s.real("target.energy"), 0.5 * 3.55 * 0.03 * 0.03 + 0.5 * 0.003583 * 9.0, 1e-12);
  EXPECT_NEAR(s.real("target.px"), 3.55 * 0.03, 1e-12);
}

// The whole initial state is parameters: each value set through the FMU is the output at t = 0.
TEST(PlantFmu, EveryInitialStateParameterIsTheOutputAtTimeZero) {
  const LoadedFmu fmu(DUALCAP_PLANT_FMU);
  Slave s(fmu, "plant");
  ASSERT_EQ(s.setup(), fmi2OK);
  ASSERT_EQ(s.enter_init(), fmi2OK);
  // Explicit rates need the approach speed off (it would derive them).
  ASSERT_EQ(s.set("init.approach_speed", 0.0), fmi2OK);
  struct Given {
    std::string parameter, output;
    double value;
  };
  std::vector<Given> given{{"init.base.x", "base.x", 0.011},      {"init.base.y", "base.y", -0.012},
                           {"init.base.theta", "base.theta", 0.05}, {"init.base.vx", "base.vx", 0.004},
                           {"init.base.vy", "base.vy", -0.003},   {"init.base.omega", "base.omega", 0.02},
                           {"init.target.theta", "target.theta", 0.7}, {"init.target.vx", "target.vx", 0.015},
                           {"init.target.vy", "target.vy", -0.025}, {"init.target.omega", "target.omega", -1.25}};
  for (int k = 0; k < 2; ++k) {
    for (int j = 0; j < 3; ++j) {
      const double q = (k == 0 ? 1.0 : -1.0) * (0.3 + 0.25 * j);
      given.push_back({"init." + arm_name(k, "q", j), arm_name(k, "q", j), q});
      given.push_back({"init." + arm_name(k, "qd", j), arm_name(k, "qd", j), 0.01 * (j + 1) * (k == 0 ? 1 : -2)});
    }
  }
  for (const Given& g : given) ASSERT_EQ(s.set(g.parameter, g.value), fmi2OK) << g.parameter;
  ASSERT_EQ(s.set("init.target.dx", 0.004), fmi2OK);
  ASSERT_EQ(s.set("init.target.dy", -0.006), fmi2OK);
  ASSERT_EQ(s.exit_init(), fmi2OK);
  for (const Given& g : given) EXPECT_EQ(s.real(g.output), g.value) << g.output;
  // The target offsets are from the midpoint between the tip-sphere centres at that pose.
  EXPECT_NEAR(s.real("target.x"), 0.5 * (s.real("tip1.x") + s.real("tip2.x")) + 0.004, 1e-15);
  EXPECT_NEAR(s.real("target.y"), 0.5 * (s.real("tip1.y") + s.real("tip2.y")) - 0.006, 1e-15);
  // And the tips are where those joint angles and that base pose put them.
  const auto tips = tips_from_joints(s);
  EXPECT_NEAR(s.real("tip1.x"), tips[0].x(), 1e-14);
  EXPECT_NEAR(s.real("tip2.y"), tips[1].y(), 1e-14);
}

TEST(PlantFmu, ExplicitRatesWithAnApproachSpeedAreRefusedNamingTheVariable) {
  const LoadedFmu fmu(DUALCAP_PLANT_FMU);
  LogCapture log;
  Slave s(fmu, "plant", &log);
  ASSERT_EQ(s.setup(), fmi2OK);
  ASSERT_EQ(s.enter_init(), fmi2OK);
  ASSERT_EQ(s.set("init.arm2.qd[2]", 0.1), fmi2OK);  // init.approach_speed keeps its 0.25
  EXPECT_EQ(s.exit_init(), fmi2Error);
  EXPECT_TRUE(log.contains("invalid parameter init.arm2.qd[2] = 0.1: init.arm2.qd[2] must be 0 while "
                           "init.approach_speed is not 0"));
}

TEST(PlantFmu, WrenchInputsDeliverTheirImpulse) {
  const LoadedFmu fmu(DUALCAP_PLANT_FMU);
  Slave s(fmu, "plant");
  s.initialize();
  const double px0 = s.real("robot.px"), tpx0 = s.real("target.px"), tpy0 = s.real("target.py");
  const double tomega0 = s.real("target.omega");
  ASSERT_EQ(s.set("tip1.fx", -1.5), fmi2OK);
  ASSERT_EQ(s.set("tip2.fy", 0.5), fmi2OK);
  ASSERT_EQ(s.set("target.fx", 0.8), fmi2OK);
  ASSERT_EQ(s.set("target.fy", -0.2), fmi2OK);
  ASSERT_EQ(s.set("target.mz", 0.01), fmi2OK);
  const int n = 100;
  for (int k = 0; k < n; ++k) ASSERT_EQ(s.step(k * kStep, kStep), fmi2OK);
  const double t = n * kStep;
  EXPECT_NEAR(s.real("robot.px") - px0, -1.5 * t, 1e-9);  // impulse = F t
  EXPECT_NEAR(s.real("target.px") - tpx0, 0.8 * t, 1e-12);
  EXPECT_NEAR(s.real("target.py") - tpy0, -0.2 * t, 1e-12);
  EXPECT_NEAR(s.real("target.omega") - tomega0, 0.01 / 0.003583 * t, 1e-9);
}

TEST(PlantFmu, EnergyIsConservedWithoutInputs) {
  const LoadedFmu fmu(DUALCAP_PLANT_FMU);
  Slave s(fmu, "plant");
  s.initialize();
  const double e0 = s.real("robot.energy");
  ASSERT_GT(e0, 0.0);  // the approach: the robot moves
  for (int k = 0; k < 500; ++k) ASSERT_EQ(s.step(k * kStep, kStep), fmi2OK);
  EXPECT_NEAR(s.real("robot.energy"), e0, 1e-7 * e0);
}

TEST(PlantFmu, SolverFailureIsADiscardedStep) {
  const LoadedFmu fmu(DUALCAP_PLANT_FMU);
  LogCapture log;
  Slave s(fmu, "plant", &log, true);
  ASSERT_EQ(s.setup(), fmi2OK);
  ASSERT_EQ(s.enter_init(), fmi2OK);
  ASSERT_EQ(s.set_int("solver.max_steps", 1), fmi2OK);
  ASSERT_EQ(s.exit_init(), fmi2OK);
  ASSERT_EQ(s.set("arm1.tau[1]", 50.0), fmi2OK);
  const fmi2Status st = s.step(0.0, 0.5);  // one internal step cannot cover it
  EXPECT_EQ(st, fmi2Discard);
  fmi2Real last = -1.0;
  ASSERT_EQ(fmu.lib().GetRealStatus(s.component(), fmi2LastSuccessfulTime, &last), fmi2OK);
  EXPECT_GE(last, 0.0);
  EXPECT_LT(last, 0.5);
  EXPECT_TRUE(log.contains("fmi2DoStep: step from 0 ended at"));
}

}  // namespace
}  // namespace dualcap::test
