// Target path tracking (Sec. 4.1) in vector form.
//
// The paper writes the law with slopes (a_t = ydot_t / xdot_t, a_h, intercepts b_t, b_h), which
// are undefined for vertical target paths, for theta_h = 90 deg with a horizontal target path,
// and for a target at rest. Here both lines are kept as point + unit direction:
//   l_t: x_p + alpha u_t,   u_t = v_t / |v_t|                          (Eqs. 10-12)
//   l_h: p_h + beta  u_h,   u_h = R(theta_h) u_t                       (Eqs. 13-16)
// R(theta_h) u_t has slope (a_t + tan theta_h) / (1 - a_t tan theta_h): exactly Eq. (14).
// Q = x_p + alpha u_t = p_h + beta u_h (Eq. 17) is a 2x2 linear system in (alpha, beta), solved by
// Cramer's rule; its determinant is cross(u_t, u_h) = sin theta_h, so the lines are parallel
// exactly when theta_h is 0 or pi. Then |Q - x_p| = |alpha| and |Q - p_h| = |beta|.
//
// Sense of theta_h: the paper rotates the target's direction by +theta_h for either arm, which
// is not mirror-symmetric while the robot is. The mirror image of R(+theta_h) u_t is
// R(-theta_h) u_t', so a mirror-symmetric law must choose between the two hand paths by a rule
// that does not name an arm. first_confluence takes the one whose confluence point the target
// reaches first (the smallest alpha > 0; if neither lies ahead, the nearest behind): with the
// target coming towards the hand after the other hand's impact, that is the path on which the
// hand meets it head-on, its velocity closing the distance between the hands ("when theta_h is
// smaller than 90 deg, the hand velocity is applied in a direction that reduces the distance
// between the hands", Sec. 6.2); with the target passing beside the hand, the one that crosses
// its path ahead of it. The two paths coincide at theta_h = 90 deg, and both give Q = p_h when
// the hand is on the target's path, so the choice is continuous there.
//
// Sign of the hand velocity (Eq. 22 says only "by the positional relationship"): the hand moves
// along l_h towards Q, i.e. v_h^d = sgn(beta) ||v_h^d|| u_h. The printed Eq. (22) always takes
// the + sign of Eq. (21); moving towards Q is the only choice under which Eq. (18) can hold.
#include "dualcap/controller/path_tracking.hpp"

#include <cmath>

#include "dualcap/field_checks.hpp"

namespace dualcap::controller {

namespace {

constexpr double kPi = 3.14159265358979323846;
// |sin theta_h| below this: the hand path is parallel to the target path and Q does not exist.
constexpr double kParallelSine = 1e-12;

}  // namespace

void PathTrackingParameters::validate() const {
  using namespace checks;
  require_in_closed("", "tracking_angle", tracking_angle, 0.0, kPi, "finite and in [0, pi]");
  require_positive("", "speed_ratio", speed_ratio);
  require_finite("", "contact_angle", contact_angle);
  require_positive("", "target_radius", target_radius);
  require_non_negative("", "confluence_offset", confluence_offset);
  require_non_negative("", "rest_speed", rest_speed);
  require_positive("", "rest_velocity", rest_velocity);
  require_positive("", "max_hand_speed", max_hand_speed);
  if (sense != TrackingSense::same_rotation && sense != TrackingSense::first_confluence) {
    reject("", "sense", "0 (same rotation) or 1 (first confluence point)", static_cast<double>(sense));
  }
}

PathTrackingResult track_target_path(const PathTrackingParameters& params, const Vec2& hand,
                                     const Vec2& target_position, const Vec2& target_velocity) {
  PathTrackingResult result;

  // Eq. (11): the contact point lies on the side of the target facing the hand.
  const double side = hand.x() > target_position.x() ? 1.0 : -1.0;
  const Vec2 normal(std::cos(params.contact_angle), std::sin(params.contact_angle));
  result.contact_point = target_position + side * params.target_radius * normal;
  result.aim_point = result.contact_point + side * params.confluence_offset * normal;
  const Vec2& x_p = result.aim_point;

  const double target_speed = target_velocity.norm();
  if (target_speed < params.rest_velocity) {
    // No predicted path: approach the contact point directly.
    result.kind = TrackingCase::at_rest;
    result.confluence_point = x_p;
    const Vec2 to_aim = x_p - hand;
    const double distance = to_aim.norm();
    if (distance > 0.0 && params.rest_speed > 0.0) {
      result.hand_speed = params.rest_speed;
      result.hand_velocity = (params.rest_speed / distance) * to_aim;
    }
    return result;
  }

  const Vec2 u_t = target_velocity / target_speed;  // Eq. (10): direction of l_t
  const double c = std::cos(params.tracking_angle);
  const double s = std::sin(params.tracking_angle);
  if (std::abs(s) < kParallelSine) {  // the determinant of Eq. (17) is sin theta_h
    result.kind = TrackingCase::parallel;
    return result;
  }
  // Eq. (14) for the sense sigma = +-1, and Eq. (17) by Cramer's rule for it.
  const Vec2 d = hand - x_p;
  struct Line {
    Vec2 u_h;
    double alpha, beta;  // Q = x_p + alpha u_t = p_h + beta u_h
  };
  const auto line = [&](double sigma) {
    const Vec2 u_h(c * u_t.x() - sigma * s * u_t.y(), sigma * s * u_t.x() + c * u_t.y());
    const double det = cross(u_t, u_h);
    return Line{u_h, cross(d, u_h) / det, cross(d, u_t) / det};
  };
  Line chosen = line(1.0);
  if (params.sense == TrackingSense::first_confluence) {
    const Line other = line(-1.0);
    const bool ahead = chosen.alpha > 0.0, other_ahead = other.alpha > 0.0;
    const bool take_other = ahead && other_ahead ? other.alpha < chosen.alpha
                                                 : (other_ahead || (!ahead && other.alpha > chosen.alpha));
    if (take_other) chosen = other;
  }
  const Vec2& u_h = chosen.u_h;
  const double alpha = chosen.alpha;
  const double beta = chosen.beta;
  result.kind = TrackingCase::confluence;
  result.confluence_point = x_p + alpha * u_t;

  // Eq. (19): ||v_h^d|| = K_h |Q - p_h| / |Q - x_p| |v_t|, compared without dividing so that
  // Q at the contact point (alpha -> 0) gives the cap rather than inf or nan.
  const double numerator = params.speed_ratio * std::abs(beta) * target_speed;
  const double denominator = std::abs(alpha);
  if (numerator >= params.max_hand_speed * denominator) {
    result.hand_speed = params.max_hand_speed;
    result.speed_capped = numerator > 0.0;
  } else {
    result.hand_speed = numerator / denominator;
  }
  if (beta == 0.0) result.hand_speed = 0.0;  // already at Q: no direction to move in

  // Eqs. (21)-(22) with the sign resolved towards Q.
  result.hand_velocity = (beta > 0.0 ? result.hand_speed : -result.hand_speed) * u_h;
  return result;
}

}  // namespace dualcap::controller
