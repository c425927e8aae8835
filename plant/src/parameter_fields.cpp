#include "dualcap/plant/parameter_fields.hpp"

#include <limits>
#include <string>

namespace dualcap::plant {
namespace {

std::string arm_name(int k) { return "arm" + std::to_string(k + 1); }
std::string indexed(const std::string& name, int one_based) { return name + "[" + std::to_string(one_based) + "]"; }

ParameterFields<PlantParameters> make_robot_fields() {
  FieldTableBuilder<PlantParameters> b;
  using R = FieldRule;
  b.real("base.mass", "kg", R::positive, "base.mass", "Mass of the robot base (Table 1)",
         [](auto& p) -> auto& { return p.base.mass; });
  b.real("base.inertia", "kg.m2", R::positive, "base.inertia",
         "Moment of inertia of the base about its centre of mass (Table 1)",
         [](auto& p) -> auto& { return p.base.inertia; });
  b.real("base.width", "m", R::positive, "base.width", "Base width along base x (l_b1)",
         [](auto& p) -> auto& { return p.base.width; });
  b.real("base.depth", "m", R::positive, "base.depth", "Base depth along base y (l_b2)",
         [](auto& p) -> auto& { return p.base.depth; });
  for (int k = 0; k < kArms; ++k) {
    const std::string arm = arm_name(k);
    const std::string field = "arms[" + std::to_string(k) + "]";
    const std::string which = k == 0 ? " of arm 1 (left)" : " of arm 2 (right)";
    b.real(arm + ".shoulder_x", "m", R::any, field + ".shoulder.x", "Shoulder joint x in the base frame" + which,
           [k](auto& p) -> auto& { return p.arms[k].shoulder.x(); });
    b.real(arm + ".shoulder_y", "m", R::any, field + ".shoulder.y", "Shoulder joint y in the base frame" + which,
           [k](auto& p) -> auto& { return p.arms[k].shoulder.y(); });
    for (int j = 0; j < kLinksPerArm; ++j) {
      const std::string link = arm + ".link" + std::to_string(j + 1);
      const std::string lfield = field + ".links[" + std::to_string(j) + "]";
      const std::string of = " of link " + std::to_string(j + 1) + which;
      b.real(link + ".mass", "kg", R::positive, lfield + ".mass", "Mass" + of + " (Table 1)",
             [k, j](auto& p) -> auto& { return p.arms[k].links[j].mass; });
      b.real(link + ".inertia", "kg.m2", R::positive, lfield + ".inertia",
             "Moment of inertia about the centre of mass" + of + " (Table 1)",
             [k, j](auto& p) -> auto& { return p.arms[k].links[j].inertia; });
      b.real(link + ".length", "m", R::positive, lfield + ".length",
             "Joint-to-joint length" + of + (j == 2 ? " (to the tip-sphere centre)" : ""),
             [k, j](auto& p) -> auto& { return p.arms[k].links[j].length; });
      b.real(link + ".com_ratio", "", R::positive, lfield + ".com_ratio",
             "Centre of mass at com_ratio * length from the proximal joint" + of,
             [k, j](auto& p) -> auto& { return p.arms[k].links[j].com_ratio; })
          .max = 1.0;
    }
  }
  b.real("tip.radius", "m", R::positive, "tip_radius", "Radius r_s of the hand-tip spheres (d / 2)",
         [](auto& p) -> auto& { return p.tip_radius; });
  b.real("target.radius", "m", R::positive, "target.radius", "Radius r_t of the target disc",
         [](auto& p) -> auto& { return p.target.radius; });
  return b.take();
}

ParameterFields<PlantParameters> make_target_inertia_fields() {
  FieldTableBuilder<PlantParameters> b;
  b.real("target.mass", "kg", FieldRule::positive, "target.mass", "Mass of the target (Table 1)",
         [](auto& p) -> auto& { return p.target.mass; });
  b.real("target.inertia", "kg.m2", FieldRule::positive, "target.inertia",
         "Moment of inertia of the target (Table 1 value, docs/MODEL.md §1.5)",
         [](auto& p) -> auto& { return p.target.inertia; });
  return b.take();
}

// Each field's library name is its own name: InitialConditions::validate() reports them so.
ParameterFields<InitialConditions> make_initial_condition_fields() {
  FieldTableBuilder<InitialConditions> b;
  const auto init = [&b](const std::string& name, const char* unit, const std::string& description, auto member) {
    b.real(name, unit, FieldRule::any, name, description, member);
  };
  init("init.approach_speed", "m/s",
       "V_h: initial hand velocities +V_h (hand 1) and -V_h (hand 2) along x with zero robot momentum; "
       "derives the joint and base rates, which must then be 0. 0: the rates below (Table 2, docs/MODEL.md §2)",
       [](auto& c) -> auto& { return c.approach_speed; });
  static constexpr const char* kPose[] = {"x", "y", "theta"};
  static constexpr const char* kRate[] = {"vx", "vy", "omega"};
  static constexpr const char* kPoseUnit[] = {"m", "m", "rad"};
  static constexpr const char* kRateUnit[] = {"m/s", "m/s", "rad/s"};
  for (int i = 0; i < 3; ++i) {
    init(std::string("init.base.") + kPose[i], kPoseUnit[i],
         std::string("Initial base ") + kPose[i] + " (centre of mass; Table 2: 0)",
         [i](auto& c) -> auto& { return c.base_pose[i]; });
  }
  for (int i = 0; i < 3; ++i) {
    init(std::string("init.base.") + kRate[i], kRateUnit[i],
         std::string("Initial base ") + kRate[i] + " (0 unless init.approach_speed = 0)",
         [i](auto& c) -> auto& { return c.base_rate[i]; });
  }
  for (int k = 0; k < kArms; ++k) {
    const std::string arm = arm_name(k);
    for (int j = 0; j < kLinksPerArm; ++j) {
      const int i = kLinksPerArm * k + j;
      const std::string joint = "joint " + std::to_string(j + 1) + " of arm " + std::to_string(k + 1);
      init(indexed("init." + arm + ".q", j + 1), "rad",
           "Initial angle of " + joint + ", relative to the previous link (Table 2)",
           [i](auto& c) -> auto& { return c.joint_angles[i]; });
      init(indexed("init." + arm + ".qd", j + 1), "rad/s", "Initial rate of " + joint + " (0 unless init.approach_speed = 0)",
           [i](auto& c) -> auto& { return c.joint_rates[i]; });
    }
  }
  init("init.target.dx", "m",
       "Initial target x offset from the midpoint between the tip-sphere centres (Table 2: 0; the default "
       "reading: 10 mm towards hand 2, one hand first, docs/MODEL.md §2)",
       [](auto& c) -> auto& { return c.target_offset.x(); });
  init("init.target.dy", "m", "Initial target y offset from the midpoint between the tip-sphere centres (Table 2: 0)",
       [](auto& c) -> auto& { return c.target_offset.y(); });
  init("init.target.theta", "rad", "Initial target angle", [](auto& c) -> auto& { return c.target_angle; });
  init("init.target.vx", "m/s", "Initial target velocity along x", [](auto& c) -> auto& { return c.target_velocity.x(); });
  init("init.target.vy", "m/s", "Initial target velocity along y", [](auto& c) -> auto& { return c.target_velocity.y(); });
  init("init.target.omega", "rad/s", "Initial spin omega_t of the target (Table 2)",
       [](auto& c) -> auto& { return c.target_spin; });
  return b.take();
}

ParameterFields<IntegratorSettings> make_integrator_fields() {
  FieldTableBuilder<IntegratorSettings> b;
  b.integer("solver.method", "method", "Integrator: 0 CVODE Adams, 1 CVODE BDF, 2 ARKODE explicit Runge-Kutta",
            [](auto& s) -> auto& { return s.method; }, 0, 2);
  b.real("solver.rtol", "", FieldRule::positive, "relative_tolerance",
         "Relative tolerance (replaced by fmi2SetupExperiment's tolerance when defined)",
         [](auto& s) -> auto& { return s.relative_tolerance; });
  b.real("solver.atol", "", FieldRule::positive, "absolute_tolerance", "Absolute tolerance",
         [](auto& s) -> auto& { return s.absolute_tolerance; });
  b.integer("solver.max_steps", "max_internal_steps", "Maximum internal solver steps per communication step",
            [](auto& s) -> auto& { return s.max_internal_steps; }, 1,
            std::numeric_limits<double>::infinity());
  b.integer("solver.order", "order",
            "Method order, 0 = the method's default (ERK: Bogacki-Shampine 3(2)); Adams 1-12, BDF 1-5, ERK 2-6 or 8",
            [](auto& s) -> auto& { return s.order; }, 0, 12);
  return b.take();
}

}  // namespace

const ParameterFields<PlantParameters>& robot_parameter_fields() {
  static const ParameterFields<PlantParameters> fields = make_robot_fields();
  return fields;
}

const ParameterFields<PlantParameters>& target_inertia_fields() {
  static const ParameterFields<PlantParameters> fields = make_target_inertia_fields();
  return fields;
}

const ParameterFields<InitialConditions>& initial_condition_fields() {
  static const ParameterFields<InitialConditions> fields = make_initial_condition_fields();
  return fields;
}

const ParameterFields<IntegratorSettings>& integrator_fields() {
  static const ParameterFields<IntegratorSettings> fields = make_integrator_fields();
  return fields;
}

InitialConditions default_initial_conditions() {
  InitialConditions c;
  c.approach_speed = 0.25;
  c.target_offset = Vec2(kReadingTargetOffsetX, 0.0);
  return c;
}

}  // namespace dualcap::plant
