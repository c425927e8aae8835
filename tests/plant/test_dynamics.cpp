#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "dualcap/plant/robot_model.hpp"
#include "reference_kinematics.hpp"
#include "same_bits.hpp"

namespace dualcap::plant {
namespace {

using dualcap::testing::same_bits;
using testing::random_configuration;
using testing::random_rates;
using testing::reference_bodies;
using testing::reference_velocities;

std::array<Wrench2, kArms> random_wrenches(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  std::array<Wrench2, kArms> w;
  for (auto& x : w) x = {{u(rng), u(rng)}, 0.1 * u(rng)};
  return w;
}

JointVector random_torques(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  JointVector tau;
  for (int i = 0; i < kArmDof; ++i) tau[i] = u(rng);
  return tau;
}

RobotMatrix mass_matrix(const RobotModel& model, const RobotVector& q) {
  RobotKinematics kin;
  model.evaluate(q, RobotVector::Zero(), kin);
  return kin.mass_matrix;
}

TEST(Dynamics, MassMatrixIsSymmetricPositiveDefinite) {
  const RobotModel model(PlantParameters::paper());
  std::mt19937 rng(1);
  for (int trial = 0; trial < 50; ++trial) {
    const RobotMatrix h = mass_matrix(model, random_configuration(rng));
    EXPECT_LE((h - h.transpose()).norm(), 1e-15 * h.norm());
    const Eigen::SelfAdjointEigenSolver<RobotMatrix> eig(h);
    EXPECT_GT(eig.eigenvalues().minCoeff(), 1e-6) << "trial " << trial;
    EXPECT_EQ(Eigen::LLT<RobotMatrix>(h).info(), Eigen::Success);
  }
  // Total mass on the translational block: 7.695 + 4 * 0.57 + 2 * 0.56.
  const RobotMatrix h = mass_matrix(model, RobotVector::Zero());
  EXPECT_NEAR(h(0, 0), 11.095, 1e-12);
  EXPECT_NEAR(h(1, 1), 11.095, 1e-12);
  EXPECT_NEAR(h(0, 1), 0.0, 1e-15);
}

TEST(Dynamics, KineticEnergyEqualsSumOfBodyEnergies) {
  const PlantParameters p = PlantParameters::paper();
  const RobotModel model(p);
  std::mt19937 rng(2);
  for (int trial = 0; trial < 30; ++trial) {
    const RobotVector q = random_configuration(rng);
    const RobotVector qdot = random_rates(rng);
    RobotKinematics kin;
    model.evaluate(q, qdot, kin);
    const auto bodies = reference_bodies(p, q);
    const auto v = reference_velocities(p, q, qdot);
    double energy = 0.0;
    Vec2 linear = Vec2::Zero();
    double angular = 0.0;
    for (int b = 0; b < 7; ++b) {
      energy += 0.5 * bodies.mass[b] * v.velocity[b].squaredNorm() +
                0.5 * bodies.inertia[b] * v.angular_velocity[b] * v.angular_velocity[b];
      linear += bodies.mass[b] * v.velocity[b];
      angular += bodies.mass[b] * cross(bodies.com[b].position, v.velocity[b]) +
                 bodies.inertia[b] * v.angular_velocity[b];
    }
    EXPECT_NEAR(model.kinetic_energy(kin, qdot), energy, 1e-9 * energy) << "trial " << trial;
    EXPECT_NEAR(0.5 * qdot.dot(kin.mass_matrix * qdot), energy, 1e-9 * energy);
    const Momentum m = model.momentum(q, qdot);
    EXPECT_NEAR(m.linear.x(), linear.x(), 1e-8);
    EXPECT_NEAR(m.linear.y(), linear.y(), 1e-8);
    EXPECT_NEAR(m.angular, angular, 1e-8);
  }
}

// The right-hand side of Eq. (1) without c: [0; tau] + sum_k J_tip^kT [f_k; n_k].
RobotVector applied_force(const RobotKinematics& kin, const JointVector& tau,
                          const std::array<Wrench2, kArms>& wrench) {
  RobotVector force = RobotVector::Zero();
  force.tail<kArmDof>() = tau;
  for (int k = 0; k < kArms; ++k) {
    force += kin.tips[k].jacobian.transpose() *
             Eigen::Vector3d(wrench[k].force.x(), wrench[k].force.y(), wrench[k].moment);
  }
  return force;
}

// Lagrange's equations with dH/dq from a fourth-order central difference:
//   H qddot + Hdot qdot - 1/2 d(qdot^T H qdot)/dq = Q.
TEST(Dynamics, ForwardDynamicsSatisfiesLagrangesEquations) {
  const RobotModel model(PlantParameters::paper());
  std::mt19937 rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    const RobotVector q = random_configuration(rng);
    const RobotVector qdot = random_rates(rng, 2.0);
    const JointVector tau = random_torques(rng);
    const auto wrench = random_wrenches(rng);
    RobotKinematics kin;
    model.evaluate(q, qdot, kin);
    const RobotVector qddot = model.forward_dynamics(kin, tau, wrench);

    const double h = 1e-3;
    RobotMatrix hdot = RobotMatrix::Zero();
    RobotVector dtdq = RobotVector::Zero();
    for (int i = 0; i < kRobotDof; ++i) {
      const RobotVector e = RobotVector::Unit(i);
      const RobotMatrix dh =
          (-mass_matrix(model, q + 2 * h * e) + 8 * mass_matrix(model, q + h * e) -
           8 * mass_matrix(model, q - h * e) + mass_matrix(model, q - 2 * h * e)) /
          (12 * h);
      hdot += dh * qdot[i];
      dtdq[i] = 0.5 * qdot.dot(dh * qdot);
    }
    const RobotVector force = applied_force(kin, tau, wrench);
    const RobotVector residual = kin.mass_matrix * qddot + hdot * qdot - dtdq - force;
    const double scale = force.norm() + (kin.mass_matrix * qddot).norm();
    EXPECT_LT(residual.norm(), 1e-9 * scale)
        << "trial " << trial << " residual " << residual.transpose();
    // c of Eq. (1) is exactly the velocity part of Lagrange's equations.
    EXPECT_LT((kin.velocity_terms - (hdot * qdot - dtdq)).norm(), 1e-9 * (1.0 + dtdq.norm()));
  }
}

// The integrator factors H once per state and solves at it for each set of inputs (its end-of-
// interval and restart evaluations): that must be the one-shot solve to the bit, and exact.
TEST(Dynamics, OneFactorOfHServesEverySolveAtItsStateBitForBit) {
  const RobotModel model(PlantParameters::paper());
  std::mt19937 rng(11);
  for (int trial = 0; trial < 50; ++trial) {
    RobotKinematics kin;
    model.evaluate(random_configuration(rng), random_rates(rng, 2.0), kin);
    const MassMatrixFactor factor = model.factor_mass_matrix(kin);
    for (int inputs = 0; inputs < 3; ++inputs) {
      const JointVector tau = random_torques(rng);
      const auto wrench = random_wrenches(rng);
      const RobotVector shared = model.forward_dynamics(kin, factor, tau, wrench);
      const RobotVector one_shot = model.forward_dynamics(kin, tau, wrench);
      ASSERT_TRUE(same_bits(shared, one_shot)) << "trial " << trial << " inputs " << inputs;
      const RobotVector force = applied_force(kin, tau, wrench) - kin.velocity_terms;
      EXPECT_LT((kin.mass_matrix * shared - force).norm(), 1e-11 * (1.0 + force.norm()));
    }
  }
}

// Newton for the whole robot: joint torques are internal; only the tip wrenches change the
// linear momentum and the angular momentum about the origin.
TEST(Dynamics, MomentumRateEqualsExternalWrench) {
  const RobotModel model(PlantParameters::paper());
  std::mt19937 rng(4);
  for (int trial = 0; trial < 20; ++trial) {
    const RobotVector q = random_configuration(rng);
    const RobotVector qdot = random_rates(rng);
    const auto wrench = random_wrenches(rng);
    RobotKinematics kin;
    model.evaluate(q, qdot, kin);
    const RobotVector qddot = model.forward_dynamics(kin, random_torques(rng), wrench);
    const auto momentum_at = [&](double s) {
      return model.momentum(q + s * qdot + 0.5 * s * s * qddot, qdot + s * qddot);
    };
    // Light links under these torques accelerate at O(1e3): a short step keeps the
    // truncation error of the stencil small.
    const double h = 2e-5;
    const Momentum m2 = momentum_at(2 * h), m1 = momentum_at(h), n1 = momentum_at(-h),
                   n2 = momentum_at(-2 * h);
    const Vec2 dp = (-m2.linear + 8 * m1.linear - 8 * n1.linear + n2.linear) / (12 * h);
    const double dl = (-m2.angular + 8 * m1.angular - 8 * n1.angular + n2.angular) / (12 * h);
    Vec2 force = Vec2::Zero();
    double moment = 0.0;
    for (int k = 0; k < kArms; ++k) {
      force += wrench[k].force;
      moment += cross(kin.tips[k].pose_twist.position, wrench[k].force) + wrench[k].moment;
    }
    EXPECT_NEAR(dp.x(), force.x(), 1e-9 * (1 + force.norm())) << "trial " << trial;
    EXPECT_NEAR(dp.y(), force.y(), 1e-9 * (1 + force.norm())) << "trial " << trial;
    EXPECT_NEAR(dl, moment, 1e-9 * (1 + std::abs(moment))) << "trial " << trial;
  }
}

// The generalized force of a tip wrench does the same virtual work as the wrench on the tip:
// Q . dq = f . dp_tip + n dtheta_tip for any dq (tip motion from the reference kinematics).
TEST(Dynamics, TipWrenchMappingDoesTheVirtualWorkOfTheWrench) {
  const PlantParameters p = PlantParameters::paper();
  const RobotModel model(p);
  std::mt19937 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    const RobotVector q = random_configuration(rng);
    const RobotVector qdot = random_rates(rng);
    RobotKinematics kin;
    model.evaluate(q, qdot, kin);
    const JointVector no_torque = JointVector::Zero();
    const std::array<Wrench2, kArms> no_wrench{};
    const RobotVector free_motion = model.forward_dynamics(kin, no_torque, no_wrench);
    for (int k = 0; k < kArms; ++k) {
      std::array<Wrench2, kArms> wrench{};
      wrench[k] = random_wrenches(rng)[k];
      const RobotVector generalized =
          kin.mass_matrix * (model.forward_dynamics(kin, no_torque, wrench) - free_motion);
      const RobotVector dq = random_rates(rng);
      const double h = 1e-6;
      const auto plus = reference_bodies(p, q + h * dq);
      const auto minus = reference_bodies(p, q - h * dq);
      const Vec2 dp = (plus.tip[k].position - minus.tip[k].position) / (2 * h);
      const double da = (plus.tip[k].angle - minus.tip[k].angle) / (2 * h);
      const double work = wrench[k].force.dot(dp) + wrench[k].moment * da;
      EXPECT_NEAR(generalized.dot(dq), work, 1e-8 * (1 + std::abs(work))) << "trial " << trial;
    }
    // Joint torques act on the joint coordinates only.
    const JointVector tau = random_torques(rng);
    const RobotVector generalized =
        kin.mass_matrix * (model.forward_dynamics(kin, tau, no_wrench) - free_motion);
    EXPECT_LT(generalized.head<3>().norm(), 1e-12);
    EXPECT_LT((generalized.tail<kArmDof>() - tau).norm(), 1e-12);
  }
}

TEST(Dynamics, TargetIsAFreeDisc) {
  const TargetParameters target = PlantParameters::paper().target;
  const Eigen::Vector3d a = target_acceleration(target, {{7.1, -3.55}, 0.007166});
  EXPECT_DOUBLE_EQ(a.x(), 2.0);
  EXPECT_DOUBLE_EQ(a.y(), -1.0);
  EXPECT_DOUBLE_EQ(a.z(), 2.0);
  const BodyState2 s{{0.5, 1.0}, 0.3, {2.0, -1.0}, 3.0};
  const Momentum m = target_momentum(target, s);
  EXPECT_DOUBLE_EQ(m.linear.x(), 7.1);
  EXPECT_DOUBLE_EQ(m.linear.y(), -3.55);
  // r x m v = 3.55 * (0.5 * -1 - 1 * 2) plus the spin part 0.003583 * 3.
  EXPECT_NEAR(m.angular, 3.55 * -2.5 + 0.003583 * 3.0, 1e-15);
  EXPECT_NEAR(target_kinetic_energy(target, s), 0.5 * 3.55 * 5.0 + 0.5 * 0.003583 * 9.0, 1e-15);
}

}  // namespace
}  // namespace dualcap::plant
