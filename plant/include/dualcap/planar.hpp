// Planar rigid-body vocabulary shared by plant, contact and controller.
// Header-only: the three libraries exchange these, never each other's internals.
#pragma once

#include <Eigen/Core>

namespace dualcap {

using Vec2 = Eigen::Vector2d;

// Scalar cross product of two planar vectors (z component of a x b).
inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
// omega (about z) x r, for a planar vector r.
inline Vec2 cross(double omega, const Vec2& r) { return {-omega * r.y(), omega * r.x()}; }
// The vector turned by +90 degrees.
inline Vec2 perp(const Vec2& v) { return {-v.y(), v.x()}; }

// Force and moment acting on a body; the moment is about the point the consumer names
// (a tip-sphere centre, the target's centre of mass).
struct Wrench2 {
  Vec2 force = Vec2::Zero();
  double moment = 0.0;
};

// Pose and twist of a planar rigid body at a reference point.
struct BodyState2 {
  Vec2 position = Vec2::Zero();
  double angle = 0.0;
  Vec2 velocity = Vec2::Zero();
  double angular_velocity = 0.0;
};

}  // namespace dualcap
