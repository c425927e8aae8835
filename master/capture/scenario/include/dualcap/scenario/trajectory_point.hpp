// Enough of one communication point to draw the robot and the target (a case's trajectory.csv),
// in plain numbers, and the observer that is shown every point of a run. Both engines make the
// points the same way (trajectory_points(), capture_run.hpp).
#pragma once

#include <array>

namespace dualcap::scenario {

struct Point2 {
  double x = 0.0;
  double y = 0.0;
  bool operator==(const Point2&) const = default;
};

struct TrajectoryRow {
  // The plant's coordinates: base x, y, theta; arm 1's joints 1-3; arm 2's joints 1-3; target x, y, theta.
  static constexpr int kCoordinates = 12;
  static constexpr int kArms = 2;
  static constexpr int kArmPoints = 4;  // shoulder, elbow, wrist, tip-sphere centre

  double time = 0.0;
  std::array<double, kCoordinates> q{};     // m, rad
  std::array<double, kCoordinates> qdot{};  // m/s, rad/s
  std::array<std::array<Point2, kArmPoints>, kArms> joints{};
  std::array<Point2, 4> base_corners{};  // counter-clockwise from the rear left
  std::array<bool, 2> in_contact{false, false};
  std::array<double, 2> normal_force{0.0, 0.0};  // N
  double base_distance = 0.0;                     // m, target disc to base (<= 0 touching)
  int phase = 0;                                  // the capture sequence's (0 approach ... 4 grasp)
  std::array<int, 2> impacts{0, 0};
};

class RunObserver {
 public:
  virtual ~RunObserver() = default;
  // Every communication point from t = 0 on, before the outcome rules see it. Must not allocate.
  virtual void on_point(const TrajectoryRow& row) = 0;
};

}  // namespace dualcap::scenario
