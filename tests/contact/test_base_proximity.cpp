// Signed distance from the target disc to the base rectangle, against hand-computed geometry.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dualcap/contact/base_proximity.hpp"

namespace dualcap::contact {
namespace {

using std::numbers::pi;
constexpr double r_t = 0.1;
const BaseGeometry base;  // 0.32 m x 0.22 m: half extents 0.16, 0.11

TEST(BaseProximity, InitialConfigurationFromNotes) {
  // docs/MODEL.md §2: target at (0, 0.3365) is 0.1265 m from the base front face (surface to surface).
  EXPECT_NEAR(target_base_distance(base, Vec2::Zero(), 0.0, Vec2(0.0, 0.3365), r_t), 0.1265, 1e-12);
}

TEST(BaseProximity, AxisAlignedFaces) {
  const Vec2 c(0.5, -0.25);
  EXPECT_NEAR(target_base_distance(base, c, 0.0, c + Vec2(0.4, 0.05), r_t), 0.4 - 0.16 - r_t, 1e-12);
  EXPECT_NEAR(target_base_distance(base, c, 0.0, c + Vec2(-0.3, -0.1), r_t), 0.3 - 0.16 - r_t, 1e-12);
  EXPECT_NEAR(target_base_distance(base, c, 0.0, c + Vec2(0.1, -0.25), r_t), 0.25 - 0.11 - r_t, 1e-12);
  // Touching exactly: zero.
  EXPECT_NEAR(target_base_distance(base, c, 0.0, c + Vec2(0.0, 0.11 + r_t), r_t), 0.0, 1e-12);
}

TEST(BaseProximity, CornerRegionsUseEuclideanDistanceToCorner) {
  const Vec2 beyond(0.03, 0.04);  // 0.05 m from the corner, diagonally out
  for (const double sx : {-1.0, 1.0}) {
    for (const double sy : {-1.0, 1.0}) {
      const Vec2 p(sx * (0.16 + beyond.x()), sy * (0.11 + beyond.y()));
      EXPECT_NEAR(target_base_distance(base, Vec2::Zero(), 0.0, p, r_t), 0.05 - r_t, 1e-12)
          << sx << ", " << sy;
    }
  }
}

TEST(BaseProximity, InsideIsMinusDepthToNearestFace) {
  // Centre 0.02 m below the front face: penetration depth of the centre 0.02.
  EXPECT_NEAR(target_base_distance(base, Vec2::Zero(), 0.0, Vec2(0.05, 0.09), r_t), -0.02 - r_t, 1e-12);
  // At the base centre the nearest face is the front/back one (0.11 < 0.16).
  EXPECT_NEAR(target_base_distance(base, Vec2::Zero(), 0.0, Vec2::Zero(), r_t), -0.11 - r_t, 1e-12);
  // Near a side face: 0.01 inside it.
  EXPECT_NEAR(target_base_distance(base, Vec2::Zero(), 0.0, Vec2(-0.15, 0.0), r_t), -0.01 - r_t, 1e-12);
}

TEST(BaseProximity, RotatedBase) {
  // Base turned by 90 degrees: its 0.32 m width now lies along the inertial y axis.
  const Vec2 c(1.0, 2.0);
  EXPECT_NEAR(target_base_distance(base, c, pi / 2.0, c + Vec2(0.0, 0.5), r_t), 0.5 - 0.16 - r_t, 1e-12);
  EXPECT_NEAR(target_base_distance(base, c, pi / 2.0, c + Vec2(0.5, 0.0), r_t), 0.5 - 0.11 - r_t, 1e-12);

  // Turned by 30 degrees: a point placed along the rotated front-face normal, and one beyond the
  // rotated corner, built from the base axes in the test.
  const double a = pi / 6.0;
  const Vec2 ex(std::cos(a), std::sin(a));
  const Vec2 ey(-std::sin(a), std::cos(a));
  EXPECT_NEAR(target_base_distance(base, c, a, c + 0.05 * ex + (0.11 + 0.3) * ey, r_t), 0.3 - r_t, 1e-12);
  const Vec2 corner = c + 0.16 * ex - 0.11 * ey;
  EXPECT_NEAR(target_base_distance(base, c, a, corner + 0.06 * ex - 0.08 * ey, r_t), 0.1 - r_t, 1e-12);
  // Inside the rotated base, 0.03 from its left face.
  EXPECT_NEAR(target_base_distance(base, c, a, c - 0.13 * ex + 0.02 * ey, r_t), -0.03 - r_t, 1e-12);
  // The same inertial point seen by an unrotated base is elsewhere relative to it.
  const Vec2 p = c + 0.05 * ex + 0.41 * ey;
  EXPECT_GT(std::fabs(target_base_distance(base, c, 0.0, p, r_t) - (0.3 - r_t)), 1e-3);
}

}  // namespace
}  // namespace dualcap::contact
