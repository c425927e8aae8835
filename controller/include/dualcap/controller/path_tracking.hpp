// Target path-tracking law (Sec. 4.1, Eqs. 10-22) in vector form: valid for vertical and
// horizontal target paths, theta_h = 90 deg, parallel lines and a target at rest.
#pragma once

#include "dualcap/planar.hpp"

namespace dualcap::controller {

// Which of the two hand paths at theta_h to the target's path the hand takes (docs/MODEL.md §4).
enum class TrackingSense : int {
  same_rotation = 0,     // u_h = R(+theta_h) u_t for either arm (the earlier reading)
  first_confluence = 1,  // of R(+-theta_h) u_t, the one whose Q the target reaches first
};

struct PathTrackingParameters {
  double tracking_angle = 65.0 * 3.14159265358979323846 / 180.0;  // theta_h, rad, in [0, pi]
  double speed_ratio = 7.0;        // K_h (Eq. 19)
  double contact_angle = 0.0;      // theta_p, rad (Sec. 6: 0)
  double target_radius = 0.1;      // r_t, m
  double confluence_offset = 0.0;  // m; r_s makes the hand centre arrive touching (docs/MODEL.md §4)
  TrackingSense sense = TrackingSense::first_confluence;
  double rest_speed = 0.0;         // m/s; hand speed towards x_p when the target is at rest
  // m/s; |v_t| below this counts as at rest. 1 mm/s: such a target drifts less than 30 mm over
  // the 30 s run, less than the 45 mm start gap, so it would not reach a hand by itself, and
  // Eq. (19)'s speed, proportional to |v_t|, would not bring a hand to it either.
  double rest_velocity = 1e-3;
  // m/s; caps Eq. (19), which grows without bound as the target's contact point nears Q.
  double max_hand_speed = 1.0;
  void validate() const;           // throws std::invalid_argument naming the field
};

enum class TrackingCase {
  confluence,  // lines intersect: hand heads for Q (Eqs. 17-22)
  parallel,    // hand path parallel to the target path: no Q, hand holds still
  at_rest,     // target not moving: hand heads for x_p at rest_speed
};

struct PathTrackingResult {
  TrackingCase kind = TrackingCase::confluence;
  Vec2 contact_point = Vec2::Zero();     // x_p on the target surface (Eq. 11)
  Vec2 aim_point = Vec2::Zero();         // x_p moved outward by confluence_offset: on the line l_t
  Vec2 confluence_point = Vec2::Zero();  // Q (Eq. 17); at rest: the aim point; parallel: zero
  Vec2 hand_velocity = Vec2::Zero();     // v_h^d (Eq. 22)
  double hand_speed = 0.0;               // ||v_h^d|| (Eq. 19), after the max_hand_speed cap
  bool speed_capped = false;             // Eq. (19) exceeded max_hand_speed
};

// hand: tip-sphere centre p_h; target: centre of mass p_t and velocity v_t. No allocation.
PathTrackingResult track_target_path(const PathTrackingParameters& params, const Vec2& hand,
                                     const Vec2& target_position, const Vec2& target_velocity);

}  // namespace dualcap::controller
