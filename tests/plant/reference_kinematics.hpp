// Test support: an independent, deliberately plain forward kinematics of the robot (positions
// and angles only, straight from docs/MODEL.md §2), and random states. The model under test is
// checked against finite differences of these, never against its own jacobians.
#pragma once

#include <array>
#include <random>

#include "dualcap/plant/parameters.hpp"
#include "dualcap/plant/state.hpp"

namespace dualcap::plant::testing {

struct Pose {
  Vec2 position = Vec2::Zero();
  double angle = 0.0;
};

struct ReferenceBodies {
  // Centre of mass and angle of base, arm 1 links 1-3, arm 2 links 1-3.
  std::array<Pose, 7> com{};
  std::array<double, 7> mass{};
  std::array<double, 7> inertia{};
  std::array<Pose, kArms> tip{};  // tip-sphere centre and link 3 angle
};

ReferenceBodies reference_bodies(const PlantParameters& p, const RobotVector& q);

// Finite-difference velocity (central, step h along qdot) of every body.
struct BodyVelocities {
  std::array<Vec2, 7> velocity{};
  std::array<double, 7> angular_velocity{};
};
BodyVelocities reference_velocities(const PlantParameters& p, const RobotVector& q,
                                    const RobotVector& qdot, double h = 1e-6);

// Configurations away from nothing in particular: any base pose, any joint angles, rates O(1).
RobotVector random_configuration(std::mt19937& rng);
RobotVector random_rates(std::mt19937& rng, double scale = 1.0);

}  // namespace dualcap::plant::testing
