// Capture controller (Sec. 4): sequence -> desired hand twists (Eqs. 23-26) -> resolved motion
// rate control through the generalized Jacobian -> joint-rate servo torques.
//
// Joint-rate servo, tau = G (phidot_d - phidot), sampled at h with the torque held (ZOH). Over
// one step the joint-rate error obeys e_{n+1} ~= (I - h G H*^-1) e_n, H* = H_m - H_bm^T H_b^-1 H_bm
// the inertia the joints see with the base floating. The loop is stable for h G / lambda < 2 and
// free of overshoot below 1 for every eigenvalue lambda of H*; the slowest mode has the time
// constant lambda_max / G. Measured on the paper robot (tests/controller, ServoLoop):
//   Table 2 pose: lambda(H*) = 0.0047 ... 0.092 kg m^2;
//   elbow sweeps 0.0015, 20000 random poses (joints +-1.5 rad) 0.0014 kg m^2: the smallest
//   eigenvalue belongs to a stretched elbow.
// G = 2 N m s/rad at h = 1 ms: h G / lambda_min = 0.43 at the Table 2 pose (pole 0.57, no
// overshoot) and 1.43 at worst (pole -0.43: stable, 1.4x gain margin); a higher gain would
// approach instability at the stretched elbow. Closed loop on the integrated robot, from rest
// to a 0.1 m/s approach command: hand-velocity error time constant 48 ms (lambda_max / G =
// 46 ms), error 0.8 % after 0.25 s, 0.5 % steady (the P servo's lag behind the configuration-
// dependent command).
//
// Held arms: the rate servo stops a moving arm until its hand is slower than hold_engage_speed;
// then tau = G (phidot_d - phidot) + K (phi_ref - phi), phi_ref latched there and advanced by
// h phidot_d, the joint rates that keep the hand still in the inertial frame (RMRC with a zero
// hand command, drift included). Holding in the inertial frame, not on the joint angles alone: a
// hold on the joint angles ties the hand to the base, which turns when the other arm tracks.
// Stability with the torque held over h: per joint mode of inertia lambda, the sampled PD
// x'' = -(K x + G x') / lambda is stable exactly when K h / 2 < G and G h / lambda < 2 (Jury's
// test on its 2x2 step matrix, whose determinant is 1 - G h / lambda + K h^2 / (2 lambda)); the
// hold spends K h / 2 of the damping. K = 800 N m/rad with G = 2 N m s/rad at h = 1 ms:
// K h / 2 = 0.4 (stable up to h = 5 ms). Scale at the tip: an arm of reach about 0.35 m gives
// K / 0.35^2 ~ 6500 N/m in series with the wrist's 900 N/m, so the wrist takes 88 % of the
// deflection and the rebound is the contact law's own (0.80 against 0.85 for the target's mass
// alone; tests/scenario/test_capture_physics.cpp, HeldHand). The slowest joint mode (lambda 0.092
// kg m^2) rings at sqrt(K / lambda) = 93 rad/s with damping ratio G / (2 sqrt(K lambda)) = 0.12;
// engaged at 10 mm/s, the hand overshoots its latched point by about 0.1 mm. Torques stay far
// from the limit: an impact's peak force, below 20 N at 0.3 m/s, needs about 7 N m.
//
// Singularities: the damping ramps on the effective manipulability (see the header), which also
// catches singularities of the full J* created by the base coupling while both arms' blocks are
// regular (arm 1's elbow at about +0.09 rad at the Table 2 pose, where |det J*_11| = 1.1e-3).
#include "dualcap/controller/capture_controller.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/LU>

namespace dualcap::controller {

namespace {

using JStar = Eigen::Matrix<double, 6, plant::kArmDof>;
using Twist6 = Eigen::Matrix<double, 6, 1>;
using JStarLu = Eigen::PartialPivLU<JStar>;

const ControllerParameters& validated(const ControllerParameters& params) {
  params.validate();
  return params;
}

// Nakamura & Hanafusa (1986): the damping grows as the manipulability w falls below w0,
//   lambda^2 = lambda0^2 (1 - w / w0)^2 for w < w0, 0 otherwise,
// so the inverse is exact away from singularities and bounded at them.
double damping_squared(double manipulability, double threshold, double lambda0) {
  if (!(manipulability < threshold)) return 0.0;
  const double ramp = 1.0 - manipulability / threshold;
  return lambda0 * lambda0 * ramp * ramp;
}

// x with a x = b for the damped matrix; LDLT's solve treats vanishing pivots as zero (the
// pseudo-inverse of D), so x is finite even if a is singular (lambda0 = 0).
Twist6 damped_solve(const Eigen::Matrix<double, 6, 6>& a, const Twist6& b) {
  return Eigen::LDLT<Eigen::Matrix<double, 6, 6>>(a).solve(b);
}

// Joint rates for the task rates `rhs` = xdot_h^d - drift. Per-arm damping acts on that arm's
// task rows: phidot = J*^T (J* J*^T + diag(l1^2 I3, l2^2 I3))^-1 rhs. Then J* phidot =
// rhs - Lambda y, so an undamped arm still gets its command exactly; the matrix is positive
// definite whenever the undamped arms' rows are independent. No allocation (fixed sizes).
plant::JointVector resolve_joint_rates(const JStar& jstar, const JStarLu& lu,
                                       const Twist6& rhs, const std::array<double, 2>& lambda_sq,
                                       double fallback_lambda_sq) {
  if (lambda_sq[0] == 0.0 && lambda_sq[1] == 0.0) {
    const plant::JointVector exact = lu.solve(rhs);  // inf or NaN where a pivot is zero
    if (exact.allFinite()) return exact;
    // Only with manipulability_threshold = 0: J* exactly singular. Damp both arms.
    const Eigen::Matrix<double, 6, 6> a =
        jstar * jstar.transpose() + fallback_lambda_sq * Eigen::Matrix<double, 6, 6>::Identity();
    return jstar.transpose() * damped_solve(a, rhs);
  }
  Eigen::Matrix<double, 6, 6> a = jstar * jstar.transpose();
  for (int i = 0; i < 3; ++i) {
    a(i, i) += lambda_sq[0];
    a(3 + i, 3 + i) += lambda_sq[1];
  }
  return jstar.transpose() * damped_solve(a, rhs);
}

// The arm the target moves towards: the larger component of v_t along the direction to the tip.
int arm_ahead(const BodyState2& target, const std::array<Vec2, 2>& tips) {
  const double towards1 = target.velocity.dot(tips[0] - target.position);
  const double towards2 = target.velocity.dot(tips[1] - target.position);
  return towards2 > towards1 ? 1 : 0;
}

}  // namespace

std::array<bool, 2> CaptureController::held_arms(const SequenceState& seq) const {
  switch (seq.phase) {
    case Phase::contact:  // Sec. 4.2 (3): both arms stop
      return {true, true};
    case Phase::tracking:  // Sec. 4.1: "the other arm stops its operation"
      return {seq.tracking_arm != 0, seq.tracking_arm != 1};
    case Phase::captured:  // Sec. 4.2 (5): the grasp is kept, both arms held where it closed
      return {true, true};
    case Phase::approach:
    case Phase::grasp:
      return {false, false};
  }
  return {false, false};
}

CaptureController::CaptureController(const plant::PlantParameters& plant,
                                     const ControllerParameters& params)
    : model_(plant),
      params_(validated(params)),
      tracking_(params_.tracking),
      sequence_(params_.grasp, params_.impact) {
  if (params_.rest_at_approach_speed) tracking_.rest_speed = params_.approach_speed;
}

const ControllerOutputs& CaptureController::step(const ControllerInputs& in) {
  model_.evaluate_control(in.q, in.qdot, kin_);  // the tips and H's base rows: all it reads
  return step(in, kin_);
}

const ControllerOutputs& CaptureController::step(const ControllerInputs& in, const plant::RobotKinematics& kin) {
  const BodyState2 base{in.q.head<2>(), in.q[2], in.qdot.head<2>(), in.qdot[2]};
  out_.relative = relative_motion(base, in.target);
  const std::array<Vec2, 2> tips{kin.tips[0].pose_twist.position, kin.tips[1].pose_twist.position};
  out_.sequence = sequence_.update({in.time, in.in_contact, out_.relative, arm_ahead(in.target, tips)});
  const SequenceState& seq = out_.sequence;

  // Desired hand velocities v_h^{k,d}; the hand angular rates are always commanded zero.
  std::array<Vec2, 2>& v_d = out_.hand_velocity_command;
  v_d = {Vec2::Zero(), Vec2::Zero()};
  out_.confluence_point = Vec2::Zero();
  switch (seq.phase) {
    case Phase::approach:  // Sec. 4.2 (1), Table 2
      v_d[0] = Vec2(params_.approach_speed, 0.0);
      v_d[1] = Vec2(-params_.approach_speed, 0.0);
      break;
    case Phase::tracking: {  // Eqs. (23)-(26)
      if (seq.tracking_arm != 0 && seq.tracking_arm != 1) break;  // a restored state without one
      const auto arm = static_cast<std::size_t>(seq.tracking_arm);
      const PathTrackingResult track =
          track_target_path(tracking_, kin.tips[arm].pose_twist.position,
                            in.target.position, in.target.velocity);
      v_d[arm] = track.hand_velocity;
      out_.confluence_point = track.confluence_point;
      break;
    }
    case Phase::grasp:     // both hands touch: close in on the target (docs/MODEL.md §5.4)
    case Phase::captured:  // Sec. 4.2 (5): the grasp is kept: the hands move with their frame
      if (params_.grasp.rule == CaptureRule::simultaneous_touch) break;  // the earlier reading: hold
      for (std::size_t k = 0; k < 2; ++k) {
        v_d[k] = params_.grasp.frame == GraspFrame::robot
                     ? Vec2(base.velocity + cross(base.angular_velocity, Vec2(tips[k] - base.position)))
                     : in.target.velocity;
        // Closing in only until the grasp holds: a squeeze kept up after it would press the tips
        // on into the target without bound, until it slips out between them.
        if (seq.phase == Phase::captured) continue;
        const Vec2 inwards = in.target.position - tips[k];
        const double distance = inwards.norm();
        if (distance > 0.0) v_d[k] += (params_.grasp.squeeze_speed / distance) * inwards;
      }
      break;
    case Phase::contact:  // Sec. 4.2 (3): both hands hold
      break;
  }

  Twist6 xdot_d = Twist6::Zero();
  xdot_d.segment<2>(0) = v_d[0];
  xdot_d.segment<2>(3) = v_d[1];

  // phidot_d = J*^-1 (xdot_h^d - drift) (docs/MODEL.md §4): the drift carries the momentum the
  // impacts have given the robot.
  const plant::GeneralizedJacobian g = model_.generalized_jacobian(kin, in.qdot);
  const JStarLu lu(g.jstar);
  const double full_det = std::abs(lu.determinant());
  std::array<double, 2> block_det{};
  for (int k = 0; k < 2; ++k) {
    block_det[static_cast<std::size_t>(k)] =
        std::abs(g.jstar.block<3, 3>(3 * k, 3 * k).determinant());
  }
  std::array<double, 2> lambda_sq{};
  for (std::size_t k = 0; k < 2; ++k) {
    const double other = block_det[1 - k];
    // |det J*| = |det J*_jj| |det S_k|, S_k = J*_kk - J*_kj J*_jj^-1 J*_jk (Schur complement).
    const double coupled = other > 0.0 ? full_det / other : block_det[k];
    out_.manipulability[k] = block_det[k];
    out_.effective_manipulability[k] = std::min(block_det[k], coupled);
    lambda_sq[k] = damping_squared(out_.effective_manipulability[k],
                                   params_.manipulability_threshold, params_.singularity_damping);
  }
  const double fallback = params_.singularity_damping * params_.singularity_damping;
  out_.joint_rate_command = resolve_joint_rates(g.jstar, lu, xdot_d - g.drift, lambda_sq, fallback);

  // Joint-rate servo, plus the hold's stiffness on the held arms, with per-joint saturation.
  const auto phidot = in.qdot.tail<plant::kArmDof>();
  plant::JointVector torque = params_.joint_rate_gain * (out_.joint_rate_command - phidot);
  const std::array<bool, 2> held = held_arms(seq);
  if (params_.hold_stiffness > 0.0) {
    const auto phi = in.q.tail<plant::kArmDof>();
    for (int k = 0; k < 2; ++k) {
      const auto a = static_cast<std::size_t>(k);
      const int at = plant::kLinksPerArm * k;
      auto reference = hold_.reference.segment<plant::kLinksPerArm>(at);
      const bool was_engaged = hold_.held[a] && hold_.engaged[a];
      if (!held[a]) {
        hold_.engaged[a] = false;
        continue;
      }
      if (was_engaged) {  // advance by the last point's rates
        reference += (in.time - hold_.time) * hold_.rate_command.segment<plant::kLinksPerArm>(at);
      } else if (params_.hold_engage_speed == 0.0 ||
                 kin.tips[a].pose_twist.velocity.norm() <= params_.hold_engage_speed) {
        reference = phi.segment<plant::kLinksPerArm>(at);  // the arm has stopped: hold it here
        hold_.engaged[a] = true;
      } else {
        hold_.engaged[a] = false;  // still stopping under the rate servo
        continue;
      }
      torque.segment<plant::kLinksPerArm>(at) +=
          params_.hold_stiffness * (reference - phi.segment<plant::kLinksPerArm>(at));
    }
  }
  hold_.held = held;
  hold_.rate_command = out_.joint_rate_command;
  hold_.time = in.time;
  const double limit = params_.max_joint_torque;
  out_.joint_torque = torque.cwiseMax(-limit).cwiseMin(limit);
  return out_;
}

}  // namespace dualcap::controller
