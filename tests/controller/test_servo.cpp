// Joint-rate servo at a 1 ms control step (ZOH): the design bound h G / lambda_min(H*) < 1, the
// instability beyond 2, and the closed loop of controller + robot dynamics tracking a constant
// hand velocity command.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <vector>

#include "dualcap/controller/capture_controller.hpp"
#include "dualcap/plant/integrator.hpp"
#include "robot_fixtures.hpp"

namespace dualcap::controller {
namespace {

constexpr double kStep = 1e-3;  // control step, s

Eigen::Matrix<double, plant::kArmDof, 1> inertia_eigenvalues(const plant::RobotModel& model,
                                                             const plant::RobotVector& q) {
  plant::RobotKinematics kin;
  model.evaluate(q, plant::RobotVector::Zero(), kin);
  const Eigen::Matrix<double, plant::kArmDof, plant::kArmDof> h = testing::generalized_inertia(kin);
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, plant::kArmDof, plant::kArmDof>>(h)
      .eigenvalues();
}

plant::PlantState robot_at_rest() {
  plant::PlantState s;
  s.q.head<plant::kRobotDof>() = testing::table2_pose();
  s.q[plant::index::target_y] = 2.0;  // far away: no contact wrench is applied anyway
  return s;
}

TEST(ServoLoop, DefaultGainIsWellDampedAtOneMillisecond) {
  const plant::RobotModel model(plant::PlantParameters::paper());
  const auto lambda = inertia_eigenvalues(model, testing::table2_pose());
  const double gain = ControllerParameters{}.joint_rate_gain;
  std::cout << "generalized joint inertia eigenvalues [kg m^2]: " << lambda.transpose() << "\n"
            << "h G / lambda_min = " << kStep * gain / lambda.minCoeff()
            << ", slowest time constant lambda_max / G = " << lambda.maxCoeff() / gain << " s\n";
  EXPECT_GT(lambda.minCoeff(), 0.0);
  EXPECT_LT(kStep * gain / lambda.minCoeff(), 1.0);  // discrete pole in (0, 1): no overshoot
  EXPECT_GT(kStep * gain / lambda.minCoeff(), 0.2);  // but not needlessly soft
  EXPECT_LT(lambda.maxCoeff() / gain, 0.1);          // every mode settles within 0.1 s

  // The smallest joint inertia occurs with an elbow stretched: still stable there (< 2).
  double worst = lambda.minCoeff();
  for (int arm : {0, 1}) {
    for (double offset = -3.1; offset <= 3.1; offset += 0.01) {
      plant::RobotVector q = testing::table2_pose();
      q[plant::index::arm(arm) + 1] += offset;
      worst = std::min(worst, inertia_eigenvalues(model, q).minCoeff());
    }
  }
  std::cout << "smallest eigenvalue over elbow angles " << worst
            << " kg m^2: h G / lambda = " << kStep * gain / worst << "\n";
  EXPECT_LT(kStep * gain / worst, 1.6);
  // The bound the step checks warn by (servo_step_limit) is this robot's.
  EXPECT_GE(worst, kPaperRobotSmallestJointInertia);
  EXPECT_LT(worst, 1.1 * kPaperRobotSmallestJointInertia);
}

// Servo alone on the integrated robot: tau = G (phidot_d - phidot) with a constant phidot_d,
// torque held for 1 ms. Returns |error| after each step.
std::vector<double> servo_step_response(double gain, int steps) {
  const plant::PlantParameters params = plant::PlantParameters::paper();
  plant::PlantIntegrator integ(params, plant::IntegratorSettings{});
  integ.reset(0.0, robot_at_rest());
  const plant::JointVector target_rates(0.05, -0.04, 0.03, -0.05, 0.04, -0.03);
  std::vector<double> error;
  for (int n = 0; n < steps; ++n) {
    const plant::JointVector phidot =
        integ.state().qdot.segment<plant::kArmDof>(plant::index::arm1);
    error.push_back((target_rates - phidot).norm());
    plant::PlantInputs in;
    in.joint_torque = gain * (target_rates - phidot);
    integ.set_inputs(in);
    const plant::AdvanceResult r = integ.advance(integ.time() + kStep);
    EXPECT_TRUE(r.ok) << r.message;
    if (!r.ok) break;
  }
  return error;
}

TEST(ServoLoop, DiscreteStabilityBoundHoldsOnTheRobot) {
  const plant::RobotModel model(plant::PlantParameters::paper());
  const double lambda_min = inertia_eigenvalues(model, testing::table2_pose()).minCoeff();

  // Default gain: monotonic decay of the joint-rate error.
  const std::vector<double> nominal =
      servo_step_response(ControllerParameters{}.joint_rate_gain, 200);
  for (std::size_t n = 1; n < nominal.size(); ++n)
    EXPECT_LE(nominal[n], nominal[n - 1] * (1 + 1e-9));
  EXPECT_LT(nominal.back(), 0.05 * nominal.front());

  // Below 2 lambda_min / h the loop still converges; above it the fastest mode grows.
  const std::vector<double> below = servo_step_response(1.8 * lambda_min / kStep, 300);
  EXPECT_LT(below.back(), 0.05 * below.front());
  const std::vector<double> above = servo_step_response(2.3 * lambda_min / kStep, 60);
  EXPECT_GT(above.back(), 10.0 * above.front());
}

struct TrackingRun {
  std::vector<double> time;
  std::vector<double> relative_error;  // max over the hands of |v_h - v_d| / V_h
  std::vector<double> hand_rate;       // max over the hands of |omega_h|, rad/s

  double worst_error_after(double t0) const {
    double worst = 0.0;
    for (std::size_t n = 0; n < time.size(); ++n) {
      if (time[n] >= t0) worst = std::max(worst, relative_error[n]);
    }
    return worst;
  }
  double worst_rate_after(double t0) const {
    double worst = 0.0;
    for (std::size_t n = 0; n < time.size(); ++n) {
      if (time[n] >= t0) worst = std::max(worst, hand_rate[n]);
    }
    return worst;
  }
  double error_at(double t) const {
    const auto n = static_cast<std::size_t>(std::lround(t / kStep));
    return relative_error.at(n);
  }
};

TrackingRun track_approach(const plant::PlantState& start, double v_h, double duration) {
  const plant::PlantParameters params = plant::PlantParameters::paper();
  plant::PlantIntegrator integ(params, plant::IntegratorSettings{});
  integ.reset(0.0, start);
  ControllerParameters cp;
  cp.approach_speed = v_h;
  CaptureController controller(params, cp);
  plant::RobotKinematics kin;
  TrackingRun run;
  const int steps = static_cast<int>(std::lround(duration / kStep));
  for (int n = 0; n <= steps; ++n) {
    const plant::PlantState& s = integ.state();
    ControllerInputs in;
    in.q = s.q.head<plant::kRobotDof>();
    in.qdot = s.qdot.head<plant::kRobotDof>();
    in.target = s.target();
    const ControllerOutputs& out = controller.step(in);
    EXPECT_EQ(out.sequence.phase, Phase::approach);

    integ.model().evaluate(in.q, in.qdot, kin);
    double error = 0.0, rate = 0.0;
    for (std::size_t k = 0; k < 2; ++k) {
      const double e = (kin.tips[k].pose_twist.velocity - out.hand_velocity_command[k]).norm();
      error = std::max(error, e / v_h);
      rate = std::max(rate, std::abs(kin.tips[k].pose_twist.angular_velocity));
    }
    run.time.push_back(integ.time());
    run.relative_error.push_back(error);
    run.hand_rate.push_back(rate);
    if (n == steps) break;
    plant::PlantInputs pin;
    pin.joint_torque = out.joint_torque;
    integ.set_inputs(pin);
    const plant::AdvanceResult r = integ.advance(integ.time() + kStep);
    EXPECT_TRUE(r.ok) << r.message;
    if (!r.ok) break;
  }
  return run;
}

TEST(ServoLoop, HandsFollowTheApproachCommandFromRest) {
  const TrackingRun run = track_approach(robot_at_rest(), 0.1, 0.5);
  // The error decays with the slowest joint mode: its time constant should be lambda_max / G.
  const double tau = 0.1 / std::log(run.error_at(0.05) / run.error_at(0.15));
  const plant::RobotModel model(plant::PlantParameters::paper());
  const double predicted = inertia_eigenvalues(model, testing::table2_pose()).maxCoeff() /
                           ControllerParameters{}.joint_rate_gain;
  std::cout << "from rest: hand velocity error time constant " << tau
            << " s (lambda_max / G = " << predicted
            << " s); error at 0.1 / 0.25 / 0.5 s: " << 100.0 * run.error_at(0.1) << " / "
            << 100.0 * run.error_at(0.25) << " / " << 100.0 * run.error_at(0.5)
            << " %, worst hand rate after 0.25 s " << run.worst_rate_after(0.25) << " rad/s\n";
  EXPECT_NEAR(tau, predicted, 0.15 * predicted);
  EXPECT_LT(run.worst_error_after(0.25), 0.02);
  EXPECT_LT(run.worst_rate_after(0.25), 0.01);
}

TEST(ServoLoop, HandsKeepThePaperInitialApproachVelocity) {
  // The plant's initial state already moves the hands at +-V_h: the servo must hold it.
  const plant::PlantParameters params = plant::PlantParameters::paper();
  plant::PlantState start = plant::paper_initial_state(params, 3.0, 0.25);
  start.q[plant::index::target_y] = 2.0;  // keep the target out of the way
  const TrackingRun run = track_approach(start, 0.25, 0.15);
  std::cout << "from the paper's initial state: worst error " << 100.0 * run.worst_error_after(0.0)
            << " %\n";
  EXPECT_LT(run.relative_error.front(), 1e-6);  // consistent start: J* phidot + drift = command
  EXPECT_LT(run.worst_error_after(0.0), 0.03);
}

}  // namespace
}  // namespace dualcap::controller
