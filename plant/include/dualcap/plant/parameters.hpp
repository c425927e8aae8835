// Mass properties and geometry of the dual-arm robot and the target (Tables 1, 2; docs/MODEL.md §1-2).
#pragma once

#include <array>

#include "dualcap/planar.hpp"

namespace dualcap::plant {

inline constexpr int kArms = 2;
inline constexpr int kLinksPerArm = 3;

struct LinkParameters {
  double mass = 0.0;       // kg
  double inertia = 0.0;    // kg m^2, about the link's centre of mass
  double length = 0.0;     // m, joint to next joint (link 3: joint to tip-sphere centre)
  double com_ratio = 0.5;  // centre of mass at com_ratio * length from the proximal joint
};

struct ArmParameters {
  Vec2 shoulder = Vec2::Zero();  // joint 1 in the base frame, m
  std::array<LinkParameters, kLinksPerArm> links{};
};

struct BaseParameters {
  double mass = 0.0;     // kg
  double inertia = 0.0;  // kg m^2 about its centre of mass
  double width = 0.0;    // m, along base x (l_b1)
  double depth = 0.0;    // m, along base y (l_b2)
};

struct TargetParameters {
  double mass = 0.0;     // kg
  double inertia = 0.0;  // kg m^2 (Table 1 value, not a uniform disc: docs/MODEL.md §1.5)
  double radius = 0.0;   // m
};

struct PlantParameters {
  BaseParameters base;
  std::array<ArmParameters, kArms> arms{};  // arms[0] = arm 1 (left), arms[1] = arm 2 (right)
  double tip_radius = 0.0;                  // m, radius of the hand-tip sphere (d / 2)
  TargetParameters target;

  // The paper's model: Table 1 with the errata of docs/MODEL.md §1 (link 3 of arm 2 = 0.0619 m).
  static PlantParameters paper();

  // Throws std::invalid_argument naming the first bad field, e.g.
  // "arms[1].links[2].mass must be finite and > 0 (got -1)".
  void validate() const;
};

}  // namespace dualcap::plant
