#include "robot_parameters.hpp"

#include <string>

namespace dualcap::fmus {

using fmu::Check;

void RobotUnit::declare_plant_parameters(plant::PlantParameters& p, bool with_target_inertia) {
  const plant::PlantParameters paper = plant::PlantParameters::paper();  // Table 1 (docs/MODEL.md §1)
  parameter("base.mass", p.base.mass, paper.base.mass, "kg", "Mass of the robot base (Table 1)")
      .check(Check::positive).library_field("base.mass");
  parameter("base.inertia", p.base.inertia, paper.base.inertia, "kg.m2",
            "Moment of inertia of the base about its centre of mass (Table 1)")
      .check(Check::positive).library_field("base.inertia");
  parameter("base.width", p.base.width, paper.base.width, "m", "Base width along base x (l_b1)")
      .check(Check::positive).library_field("base.width");
  parameter("base.depth", p.base.depth, paper.base.depth, "m", "Base depth along base y (l_b2)")
      .check(Check::positive).library_field("base.depth");
  for (int k = 0; k < plant::kArms; ++k) {
    const std::string arm = "arm" + std::to_string(k + 1);
    const std::string field = "arms[" + std::to_string(k) + "]";
    const std::string which = k == 0 ? " of arm 1 (left)" : " of arm 2 (right)";
    plant::ArmParameters& a = p.arms[k];
    parameter(arm + ".shoulder_x", a.shoulder.x(), paper.arms[k].shoulder.x(), "m",
              "Shoulder joint x in the base frame" + which)
        .library_field(field + ".shoulder.x");
    parameter(arm + ".shoulder_y", a.shoulder.y(), paper.arms[k].shoulder.y(), "m",
              "Shoulder joint y in the base frame" + which)
        .library_field(field + ".shoulder.y");
    for (int j = 0; j < plant::kLinksPerArm; ++j) {
      const std::string link = arm + ".link" + std::to_string(j + 1);
      const std::string lfield = field + ".links[" + std::to_string(j) + "]";
      const std::string of = " of link " + std::to_string(j + 1) + which;
      plant::LinkParameters& l = a.links[j];
      const plant::LinkParameters& d = paper.arms[k].links[j];
      parameter(link + ".mass", l.mass, d.mass, "kg", "Mass" + of + " (Table 1)")
          .check(Check::positive).library_field(lfield + ".mass");
      parameter(link + ".inertia", l.inertia, d.inertia, "kg.m2",
                "Moment of inertia about the centre of mass" + of + " (Table 1)")
          .check(Check::positive).library_field(lfield + ".inertia");
      parameter(link + ".length", l.length, d.length, "m",
                "Joint-to-joint length" + of + (j == 2 ? " (to the tip-sphere centre)" : ""))
          .check(Check::positive).library_field(lfield + ".length");
      parameter(link + ".com_ratio", l.com_ratio, d.com_ratio, "",
                "Centre of mass at com_ratio * length from the proximal joint" + of)
          .check(Check::positive).max(1.0).library_field(lfield + ".com_ratio");
    }
  }
  parameter("tip.radius", p.tip_radius, paper.tip_radius, "m", "Radius r_s of the hand-tip spheres (d / 2)")
      .check(Check::positive).library_field("tip_radius");
  if (with_target_inertia) {
    parameter("target.mass", p.target.mass, paper.target.mass, "kg", "Mass of the target (Table 1)")
        .check(Check::positive).library_field("target.mass");
    parameter("target.inertia", p.target.inertia, paper.target.inertia, "kg.m2",
              "Moment of inertia of the target (Table 1 value, docs/MODEL.md §1.5)")
        .check(Check::positive).library_field("target.inertia");
  } else {
    p.target = paper.target;  // the controller's model carries the target, unused by the control law
  }
  parameter("target.radius", p.target.radius, paper.target.radius, "m", "Radius r_t of the target disc")
      .check(Check::positive).library_field("target.radius");
}

}  // namespace dualcap::fmus
