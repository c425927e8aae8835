// Path-tracking law (Sec. 4.1): vector form against the paper's slope form, geometry of the
// commanded path, arrival before the target, and the cases the slope form cannot express.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "angles.hpp"
#include "dualcap/controller/path_tracking.hpp"
#include "slope_form_reference.hpp"

namespace dualcap::controller {
namespace {

using dualcap::testing::kDeg;

// Signed angle from a to b, reduced to [0, pi): the angle between the lines they span, measured
// counter-clockwise from a as in Eq. (13).
double line_angle(const Vec2& a, const Vec2& b) {
  double angle = std::atan2(cross(a, b), a.dot(b));
  if (angle < 0.0) angle += std::numbers::pi;
  if (angle >= std::numbers::pi) angle -= std::numbers::pi;
  return angle;
}

PathTrackingParameters uncapped(double theta_h, double k_h) {
  PathTrackingParameters p;
  p.tracking_angle = theta_h;
  p.speed_ratio = k_h;
  p.max_hand_speed = 1e12;
  return p;
}

TEST(PathTracking, VectorFormEqualsSlopeFormOnRandomCases) {
  std::mt19937 rng(20240611);
  std::uniform_real_distribution<double> pos(-0.5, 0.5);
  std::uniform_real_distribution<double> vel(-0.3, 0.3);
  std::uniform_real_distribution<double> theta(10.0 * kDeg, 170.0 * kDeg);
  std::uniform_real_distribution<double> gain(0.5, 21.0);
  std::uniform_real_distribution<double> contact(-std::numbers::pi, std::numbers::pi);
  int compared = 0, same_sign = 0, opposite_sign = 0;
  for (int i = 0; i < 5000; ++i) {
    const Vec2 hand(pos(rng), pos(rng)), target(pos(rng), pos(rng)), v_t(vel(rng), vel(rng));
    const double theta_h = theta(rng);
    // Where the slope form is defined and well conditioned.
    if (std::abs(v_t.x()) < 1e-2 || std::abs(v_t.y()) < 1e-2) continue;
    if (std::abs(theta_h - 90.0 * kDeg) < 1.0 * kDeg) continue;
    const double a_t = v_t.y() / v_t.x();
    if (std::abs(1.0 - a_t * std::tan(theta_h)) < 1e-2) continue;

    PathTrackingParameters p = uncapped(theta_h, gain(rng));
    p.sense = TrackingSense::same_rotation;  // the slope form rotates by +theta_h (Eq. 14)
    p.contact_angle = contact(rng);
    p.target_radius = 0.1;
    const PathTrackingResult v = track_target_path(p, hand, target, v_t);
    const testing::SlopeFormResult s = testing::slope_form(
        p.tracking_angle, p.speed_ratio, p.contact_angle, p.target_radius, hand, target, v_t);

    ASSERT_EQ(v.kind, TrackingCase::confluence) << "case " << i;
    const double scale = 1.0 + s.confluence_point.norm();
    ASSERT_LT((v.contact_point - s.contact_point).norm(), 1e-14) << "case " << i;
    ASSERT_LT((v.confluence_point - s.confluence_point).norm(), 1e-9 * scale) << "case " << i;
    ASSERT_NEAR(v.hand_speed, s.hand_speed, 1e-8 * (1.0 + s.hand_speed)) << "case " << i;
    // Same velocity up to the sign rule: the slope form always takes the + root of Eq. (21).
    const double tol = 1e-8 * (1.0 + s.hand_speed);
    if ((v.hand_velocity - s.hand_velocity).norm() < tol) {
      ++same_sign;
    } else {
      ASSERT_LT((v.hand_velocity + s.hand_velocity).norm(), tol) << "case " << i;
      ++opposite_sign;
    }
    ++compared;
  }
  EXPECT_GT(compared, 3000);
  // Both signs occur, so the sign rule was exercised rather than agreeing by accident.
  EXPECT_GT(same_sign, 500);
  EXPECT_GT(opposite_sign, 500);
}

TEST(PathTracking, HandPathMakesTrackingAngleWithPredictedPath) {
  const std::vector<Vec2> target_velocities{{0.1, 0.0},  {-0.1, 0.0},  {0.0, 0.1},
                                            {0.0, -0.1}, {0.07, 0.05}, {-0.03, 0.08}};
  const Vec2 target(0.0, 0.3365);
  const std::vector<Vec2> hands{{0.35, 0.5}, {-0.3, 0.1}, {0.25, 0.3365}};
  int checked = 0;
  for (double deg = 45.0; deg <= 90.0; deg += 5.0) {
    for (const Vec2& v_t : target_velocities) {
      for (const Vec2& hand : hands) {
        PathTrackingParameters p = uncapped(deg * kDeg, 7.0);
        p.sense = TrackingSense::same_rotation;
        const PathTrackingResult r = track_target_path(p, hand, target, v_t);
        ASSERT_EQ(r.kind, TrackingCase::confluence);
        const Vec2& q = r.confluence_point;
        // Q lies on the predicted path through x_p and on the commanded hand path through p_h.
        EXPECT_NEAR(cross(q - r.contact_point, v_t.normalized()), 0.0, 1e-12);
        if (r.hand_speed == 0.0) continue;
        EXPECT_NEAR(cross(q - hand, r.hand_velocity.normalized()), 0.0, 1e-12);
        // The hand path makes theta_h with the target path (Eq. 13) ...
        EXPECT_NEAR(line_angle(v_t, r.hand_velocity), deg * kDeg, 1e-12)
            << deg << " deg, v_t " << v_t.transpose() << ", hand " << hand.transpose();
        // ... and the hand moves towards Q (our reading of Eq. 22's sign).
        EXPECT_GT(r.hand_velocity.dot(q - hand), 0.0);
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 150);
}

// ---- The sense of theta_h (docs/MODEL.md §4): the first confluence point.

Vec2 mirrored(const Vec2& v) { return {-v.x(), v.y()}; }

TEST(PathTrackingSense, TheLawIsMirrorSymmetric) {
  std::mt19937 rng(20261223);
  std::uniform_real_distribution<double> pos(-0.5, 0.5);
  std::uniform_real_distribution<double> vel(-0.3, 0.3);
  std::uniform_real_distribution<double> theta(10.0 * kDeg, 170.0 * kDeg);
  int asymmetric_before = 0;
  for (int i = 0; i < 2000; ++i) {
    const Vec2 hand(pos(rng), pos(rng)), target(pos(rng), pos(rng)), v_t(vel(rng), vel(rng));
    PathTrackingParameters p = uncapped(theta(rng), 7.0);
    const PathTrackingResult a = track_target_path(p, hand, target, v_t);
    const PathTrackingResult b = track_target_path(p, mirrored(hand), mirrored(target), mirrored(v_t));
    const double tol = 1e-9 * (1.0 + a.hand_speed);
    ASSERT_LT((mirrored(a.hand_velocity) - b.hand_velocity).norm(), tol) << "case " << i;
    ASSERT_LT((mirrored(a.confluence_point) - b.confluence_point).norm(), 1e-9 * (1.0 + a.confluence_point.norm()));
    p.sense = TrackingSense::same_rotation;
    const PathTrackingResult c = track_target_path(p, hand, target, v_t);
    const PathTrackingResult d = track_target_path(p, mirrored(hand), mirrored(target), mirrored(v_t));
    asymmetric_before += (mirrored(c.hand_velocity) - d.hand_velocity).norm() > tol;
  }
  EXPECT_GT(asymmetric_before, 500) << "the earlier sense is not mirror-symmetric";
}

TEST(PathTrackingSense, TheHandTakesTheConfluencePointTheTargetReachesFirst) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(-0.5, 0.5);
  std::uniform_real_distribution<double> vel(-0.3, 0.3);
  std::uniform_real_distribution<double> theta(10.0 * kDeg, 89.0 * kDeg);
  for (int i = 0; i < 2000; ++i) {
    const Vec2 hand(pos(rng), pos(rng)), target(pos(rng), pos(rng)), v_t(vel(rng), vel(rng));
    const double theta_h = theta(rng);
    const PathTrackingParameters p = uncapped(theta_h, 7.0);
    const PathTrackingResult r = track_target_path(p, hand, target, v_t);
    // Both candidate confluence points, from the two hand paths at +-theta_h.
    const Vec2 u_t = v_t.normalized();
    std::vector<double> alphas;
    for (const double sigma : {1.0, -1.0}) {
      const double c = std::cos(theta_h), s = sigma * std::sin(theta_h);
      const Vec2 u_h(c * u_t.x() - s * u_t.y(), s * u_t.x() + c * u_t.y());
      const Vec2 d = hand - r.aim_point;
      alphas.push_back(cross(d, u_h) / cross(u_t, u_h));
    }
    const double chosen = (r.confluence_point - r.aim_point).dot(u_t);
    const double first = alphas[0] > 0.0 && alphas[1] > 0.0 ? std::min(alphas[0], alphas[1])
                         : alphas[0] > 0.0                  ? alphas[0]
                         : alphas[1] > 0.0                  ? alphas[1]
                                                            : std::max(alphas[0], alphas[1]);
    ASSERT_NEAR(chosen, first, 1e-9) << "case " << i;
  }
}

TEST(PathTrackingSense, AHandAheadOfTheTargetMeetsItHeadOnAndClosesIn) {
  // After hand 1's impact the target comes towards hand 2 along the hands' line: whether hand 2
  // is a little above or below that line, it moves against the target, closing the distance
  // between the hands (Sec. 6.2); the earlier sense does so on one side only.
  const Vec2 target(0.0, 0.3365), v_t(0.05, 0.0);
  int earlier_closing = 0;
  for (const double dy : {0.01, -0.01}) {
    const Vec2 hand(0.25, 0.3365 + dy);
    PathTrackingParameters p = uncapped(65.0 * kDeg, 7.0);
    const PathTrackingResult r = track_target_path(p, hand, target, v_t);
    EXPECT_LT(r.hand_velocity.x(), 0.0) << dy;
    p.sense = TrackingSense::same_rotation;
    earlier_closing += track_target_path(p, hand, target, v_t).hand_velocity.x() < 0.0;
  }
  EXPECT_EQ(earlier_closing, 1);
}

TEST(PathTracking, NinetyDegreesOnAHorizontalPathCommandsAVerticalHandPath) {
  // a_h = (a_t + tan 90) / (1 - a_t tan 90) is undefined in the slope form: Q is the foot of the
  // perpendicular from the hand to the target path.
  const PathTrackingParameters p = uncapped(90.0 * kDeg, 3.0);
  const Vec2 hand(0.25, 0.5), target(0.0, 0.3365), v_t(0.1, 0.0);
  const PathTrackingResult r = track_target_path(p, hand, target, v_t);
  ASSERT_EQ(r.kind, TrackingCase::confluence);
  EXPECT_NEAR(r.confluence_point.x(), hand.x(), 1e-15);
  EXPECT_NEAR(r.confluence_point.y(), target.y(), 1e-15);
  EXPECT_NEAR(r.hand_velocity.x(), 0.0, 1e-15);
  EXPECT_LT(r.hand_velocity.y(), 0.0);  // down towards the path
  // Eq. (19) by hand: |Q - p_h| = 0.5 - 0.3365, |Q - x_p| = 0.25 - 0.1.
  EXPECT_NEAR(r.hand_speed, 3.0 * (0.5 - 0.3365) / (0.25 - 0.1) * 0.1, 1e-14);
}

// The hand follows the command while the target moves at constant velocity (kinematics only).
// Q stays fixed because each body moves along its own line. With D_h, D_t the distances of hand
// and contact point to Q, Eq. (19) gives dD_h/dt = -K_h |v_t| D_h / D_t, so
// D_h / D_h0 = (D_t / D_t0)^K_h: for K_h >= 1 the hand is never behind the target's schedule.
struct Arrival {
  double worst_lead = 1e9;       // min over time of D_t / D_t0 - D_h / D_h0
  double worst_law_error = 0.0;  // max |D_h/D_h0 - (D_t/D_t0)^K_h|
  double q_drift = 0.0;
  double final_hand_fraction = 0.0;  // D_h / D_h0 when D_t / D_t0 = 1 %
  double initial_time_ratio = 0.0;   // (D_h / |v_h|) / (D_t / |v_t|)
};

Arrival simulate_arrival(double k_h, const Vec2& target0, const Vec2& v_t, const Vec2& hand0) {
  const PathTrackingParameters p = uncapped(65.0 * kDeg, k_h);
  const PathTrackingResult first = track_target_path(p, hand0, target0, v_t);
  EXPECT_EQ(first.kind, TrackingCase::confluence);
  const Vec2 q0 = first.confluence_point;
  const double d_h0 = (q0 - hand0).norm(), d_t0 = (q0 - first.contact_point).norm();
  EXPECT_GT((q0 - first.contact_point).dot(v_t), 0.0) << "set-up: the target must head for Q";
  Arrival a;
  a.initial_time_ratio = (d_h0 / first.hand_speed) / (d_t0 / v_t.norm());
  const double dt = 2e-5;
  Vec2 hand = hand0, target = target0;
  for (int n = 0;; ++n) {
    // Midpoint rule: the hand's ODE is stiff-ish near arrival for large K_h.
    const PathTrackingResult r = track_target_path(p, hand, target, v_t);
    const Vec2 hand_mid = hand + 0.5 * dt * r.hand_velocity;
    const Vec2 target_mid = target + 0.5 * dt * v_t;
    hand += dt * track_target_path(p, hand_mid, target_mid, v_t).hand_velocity;
    target += dt * v_t;
    const PathTrackingResult now = track_target_path(p, hand, target, v_t);
    a.q_drift = std::max(a.q_drift, (now.confluence_point - q0).norm());
    const double fh = (q0 - hand).norm() / d_h0, ft = (q0 - now.contact_point).norm() / d_t0;
    a.worst_lead = std::min(a.worst_lead, ft - fh);
    a.worst_law_error = std::max(a.worst_law_error, std::abs(fh - std::pow(ft, k_h)));
    if (ft <= 0.01) {
      a.final_hand_fraction = fh;
      break;
    }
    if (n > 10'000'000) {
      ADD_FAILURE() << "target never reached Q";
      break;
    }
  }
  return a;
}

TEST(PathTracking, HandReachesConfluenceNoLaterThanTargetForGainAtLeastOne) {
  const Vec2 target(0.0, 0.0), v_t(0.0, 0.1);  // vertical target path: no slope form
  const Vec2 hand(0.4, 0.3);
  for (double k_h : {1.0, 2.0, 7.0, 13.0, 21.0}) {
    const Arrival a = simulate_arrival(k_h, target, v_t, hand);
    EXPECT_NEAR(a.initial_time_ratio, 1.0 / k_h, 1e-12) << "K_h " << k_h;
    EXPECT_GT(a.worst_lead, -1e-6) << "K_h " << k_h;  // never behind the target
    EXPECT_LT(a.worst_law_error, 1e-4) << "K_h " << k_h;
    EXPECT_LT(a.q_drift, 1e-9) << "K_h " << k_h;
    EXPECT_LT(a.final_hand_fraction, 0.01 + 1e-4) << "K_h " << k_h;
  }
  // Contrast: K_h < 1 leaves the hand behind, so the check above can fail.
  const Arrival slow = simulate_arrival(0.5, target, v_t, hand);
  EXPECT_LT(slow.worst_lead, -0.05);
  EXPECT_NEAR(slow.final_hand_fraction, std::sqrt(0.01), 1e-3);
}

TEST(PathTracking, OnAnObliquePathTheTimeRatioIsOneOverGain) {
  const Vec2 target(0.05, 0.3), v_t(-0.06, 0.08), hand(-0.3, 0.45);
  for (double k_h : {1.0, 3.0, 11.0}) {
    const Arrival a = simulate_arrival(k_h, target, v_t, hand);
    EXPECT_NEAR(a.initial_time_ratio, 1.0 / k_h, 1e-12);
    EXPECT_GT(a.worst_lead, -1e-6);
    EXPECT_LT(a.worst_law_error, 1e-4);
  }
}

TEST(PathTracking, TargetAtRestHeadsForContactPointAtRestSpeed) {
  PathTrackingParameters p;
  const Vec2 target(0.0, 0.3365), hand(0.3, 0.5);
  PathTrackingResult r = track_target_path(p, hand, target, Vec2::Zero());
  EXPECT_EQ(r.kind, TrackingCase::at_rest);
  EXPECT_TRUE(r.hand_velocity.allFinite());
  EXPECT_EQ(r.hand_velocity, Vec2::Zero());  // rest_speed defaults to 0: hold

  p.rest_speed = 0.05;
  r = track_target_path(p, hand, target, Vec2(1e-12, 0.0));
  EXPECT_EQ(r.kind, TrackingCase::at_rest);
  const Vec2 x_p = target + Vec2(0.1, 0.0);
  EXPECT_LT((r.contact_point - x_p).norm(), 1e-15);
  EXPECT_NEAR(r.hand_velocity.norm(), 0.05, 1e-15);
  EXPECT_NEAR(cross(r.hand_velocity, x_p - hand), 0.0, 1e-15);
  EXPECT_GT(r.hand_velocity.dot(x_p - hand), 0.0);

  r = track_target_path(p, x_p, target, Vec2::Zero());  // already there
  EXPECT_TRUE(r.hand_velocity.allFinite());
  EXPECT_EQ(r.hand_velocity, Vec2::Zero());
}

TEST(PathTracking, ParallelPathsGiveZeroVelocity) {
  for (double theta_h : {0.0, std::numbers::pi, 1e-14}) {
    PathTrackingParameters p;
    p.tracking_angle = theta_h;
    const PathTrackingResult r =
        track_target_path(p, Vec2(0.3, 0.4), Vec2(0.0, 0.3), Vec2(0.05, -0.02));
    EXPECT_EQ(r.kind, TrackingCase::parallel) << theta_h;
    EXPECT_EQ(r.hand_velocity, Vec2::Zero());
    EXPECT_TRUE(r.confluence_point.allFinite());
  }
}

TEST(PathTracking, SpeedIsCappedAsTheContactPointReachesQ) {
  PathTrackingParameters p;
  p.sense = TrackingSense::same_rotation;  // the hand placed on the R(+theta_h) line
  p.tracking_angle = 65.0 * kDeg;
  p.speed_ratio = 7.0;
  p.max_hand_speed = 0.8;
  const Vec2 target(0.0, 0.3), v_t(0.0, 0.1);
  const Vec2 x_p = target + Vec2(0.1, 0.0);
  const Vec2 u_h(-std::sin(p.tracking_angle), std::cos(p.tracking_angle));  // R(theta_h) u_t
  for (double alpha : {0.0, 1e-300, 1e-9, 1e-4}) {
    // Hand 0.2 m up-stream of Q along its own path, Q alpha ahead of x_p.
    const Vec2 q = x_p + Vec2(0.0, alpha);
    const Vec2 hand = q - 0.2 * u_h;
    const PathTrackingResult r = track_target_path(p, hand, target, v_t);
    ASSERT_EQ(r.kind, TrackingCase::confluence);
    EXPECT_TRUE(r.hand_velocity.allFinite());
    EXPECT_TRUE(r.speed_capped) << alpha;
    EXPECT_DOUBLE_EQ(r.hand_velocity.norm(), 0.8);
    EXPECT_GT(r.hand_velocity.dot(q - hand), 0.0);
  }
  // Far from Q, Eq. (19) stands: 7 * 0.2 / 0.5 * 0.1 = 0.28 m/s.
  const Vec2 q = x_p + Vec2(0.0, 0.5);
  const PathTrackingResult r = track_target_path(p, q - 0.2 * u_h, target, v_t);
  EXPECT_FALSE(r.speed_capped);
  EXPECT_NEAR(r.hand_speed, 0.28, 1e-12);
}

TEST(PathTracking, HandAtConfluencePointHolds) {
  PathTrackingParameters p;
  const Vec2 target(0.0, 0.3), v_t(0.0, 0.1);
  const Vec2 q = target + Vec2(0.1, 0.2);
  const PathTrackingResult r = track_target_path(p, q, target, v_t);
  EXPECT_EQ(r.kind, TrackingCase::confluence);
  EXPECT_EQ(r.hand_velocity, Vec2::Zero());
  EXPECT_LT((r.confluence_point - q).norm(), 1e-15);
}

TEST(PathTracking, ContactPointIsOnTheHandSideAndTheOffsetMovesTheTargetPathOutward) {
  PathTrackingParameters p;
  p.contact_angle = 30.0 * kDeg;
  p.confluence_offset = 0.1;
  const Vec2 target(0.02, 0.3), v_t(0.03, 0.08);
  const Vec2 n(std::cos(p.contact_angle), std::sin(p.contact_angle));
  for (double side : {1.0, -1.0}) {
    const Vec2 hand(target.x() + side * 0.3, 0.5);
    const PathTrackingResult r = track_target_path(p, hand, target, v_t);
    EXPECT_LT((r.contact_point - (target + side * 0.1 * n)).norm(), 1e-15);
    EXPECT_LT((r.aim_point - (target + side * 0.2 * n)).norm(), 1e-15);
    EXPECT_NEAR(cross(r.confluence_point - r.aim_point, v_t), 0.0, 1e-15);
    // The aim line runs beside the target-centre path at (r_t + offset) n, projected normal to it.
    const double clearance = std::abs(cross(r.confluence_point - target, v_t.normalized()));
    EXPECT_NEAR(clearance, 0.2 * std::abs(cross(n, v_t.normalized())), 1e-14);
  }
}

}  // namespace
}  // namespace dualcap::controller
