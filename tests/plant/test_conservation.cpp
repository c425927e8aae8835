// Invariants of the free-floating system over long runs: with internal joint torques only,
// robot momentum (linear, and angular about the origin) and target momentum never change;
// without torques the kinetic energy does not either. The drifts measured here are the
// integrator's, reported so that a change of method or tolerance shows in the log.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "dualcap/plant/robot_model.hpp"
#include "integrator_fixtures.hpp"

namespace dualcap::plant {
namespace {

using testing::kStep;

struct Drift {
  double robot_linear = 0.0;
  double robot_angular = 0.0;
  double target_linear = 0.0;
  double target_angular = 0.0;
  double energy = 0.0;
  double max_joint_rate = 0.0;
};

const char* name(IntegratorMethod m) {
  switch (m) {
    case IntegratorMethod::cvode_adams: return "cvode_adams";
    case IntegratorMethod::cvode_bdf: return "cvode_bdf";
    case IntegratorMethod::arkode_erk: return "arkode_erk";
  }
  return "?";
}

// 10 s of 1 ms steps from moving_start(); drifts relative to the initial magnitudes.
Drift measure(IntegratorMethod method, bool torques) {
  const PlantParameters p = PlantParameters::paper();
  IntegratorSettings settings;
  settings.method = method;
  PlantIntegrator integrator(p, settings);
  const PlantState start = testing::moving_start(p);
  integrator.reset(0.0, start);
  const RobotModel& model = integrator.model();

  const Momentum robot0 = model.momentum(start.robot_q(), start.robot_qdot());
  const Momentum target0 = target_momentum(p.target, start.target());
  RobotKinematics kin;
  const auto energy_of = [&](const PlantState& s) {
    model.evaluate(s.robot_q(), s.robot_qdot(), kin);
    return model.kinetic_energy(kin, s.robot_qdot()) + target_kinetic_energy(p.target, s.target());
  };
  const double energy0 = energy_of(start);

  Drift d;
  const bool ok = testing::run_steps(integrator, 10000, torques, [&](const PlantIntegrator& it) {
    const PlantState& s = it.state();
    const Momentum r = model.momentum(s.robot_q(), s.robot_qdot());
    const Momentum t = target_momentum(p.target, s.target());
    d.robot_linear =
        std::max(d.robot_linear, (r.linear - robot0.linear).norm() / robot0.linear.norm());
    d.robot_angular =
        std::max(d.robot_angular, std::abs(r.angular - robot0.angular) / std::abs(robot0.angular));
    d.target_linear =
        std::max(d.target_linear, (t.linear - target0.linear).norm() / target0.linear.norm());
    d.target_angular = std::max(d.target_angular,
                                std::abs(t.angular - target0.angular) / std::abs(target0.angular));
    d.energy = std::max(d.energy, std::abs(energy_of(s) - energy0) / energy0);
    d.max_joint_rate =
        std::max(d.max_joint_rate, s.qdot.segment<kArmDof>(index::arm1).lpNorm<Eigen::Infinity>());
  });
  EXPECT_TRUE(ok);
  EXPECT_NEAR(integrator.time(), 10.0, 1e-9);
  std::printf(
      "[ drift    ] %-11s %s: robot P %.2e, robot L %.2e, target P %.2e, target L %.2e, "
      "energy %.2e, joint rates up to %.2f rad/s\n",
      name(method), torques ? "torques" : "free   ", d.robot_linear, d.robot_angular,
      d.target_linear, d.target_angular, d.energy, d.max_joint_rate);
  return d;
}

TEST(Conservation, DefaultIntegratorKeepsMomentumUnderJointTorques) {
  const Drift d = measure(IntegratorSettings{}.method, true);
  // Below the relative tolerance asked of each step, over 10^4 steps: Bogacki-Shampine drifts
  // by 1.2e-9 (linear) and 5.0e-9 (angular) here, the order-4 table by 7e-12 and 2.4e-11
  // (docs/INTEGRATOR.md). The free target's momentum is integrated exactly.
  EXPECT_LT(d.robot_linear, IntegratorSettings{}.relative_tolerance);
  EXPECT_LT(d.robot_angular, IntegratorSettings{}.relative_tolerance);
  EXPECT_LT(d.target_linear, 1e-9);
  EXPECT_LT(d.target_angular, 1e-9);
  EXPECT_GT(d.energy, 1e-2);         // the torques do work: the run is not frozen
  EXPECT_GT(d.max_joint_rate, 1.0);  // and the arms swing through the operating range
}

TEST(Conservation, DefaultIntegratorKeepsEnergyWithoutTorques) {
  const Drift d = measure(IntegratorSettings{}.method, false);
  EXPECT_LT(d.energy, IntegratorSettings{}.relative_tolerance);
  EXPECT_LT(d.robot_linear, 1e-9);
  EXPECT_LT(d.robot_angular, 1e-9);
}

// Every method conserves to its tolerance: a restart every step (the inputs jump) makes the
// drift at most the sum of the local errors, 10^4 steps of about 1e-8. The default is the
// most accurate of the three (docs/INTEGRATOR.md); this pins that ranking.
class Conservation : public ::testing::TestWithParam<IntegratorMethod> {};

TEST_P(Conservation, DriftsNoMoreThanItsAccumulatedTolerance) {
  const Drift d = measure(GetParam(), false);
  const double bound = 1e4 * IntegratorSettings{}.relative_tolerance;
  EXPECT_LT(d.energy, bound);
  EXPECT_LT(d.robot_linear, bound);
  EXPECT_LT(d.robot_angular, bound);
  const Drift best = measure(IntegratorSettings{}.method, false);
  EXPECT_LE(best.energy, d.energy);
}

INSTANTIATE_TEST_SUITE_P(AllMethods, Conservation,
                         ::testing::Values(IntegratorMethod::cvode_adams,
                                           IntegratorMethod::cvode_bdf,
                                           IntegratorMethod::arkode_erk),
                         [](const auto& info) { return std::string(name(info.param)); });

}  // namespace
}  // namespace dualcap::plant
