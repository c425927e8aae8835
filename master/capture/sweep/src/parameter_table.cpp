#include "dualcap/sweep/parameter_table.hpp"

#include <charconv>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include "dualcap/field_error.hpp"
#include "dualcap/master/model/value_text.hpp"

namespace dualcap::sweep {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

std::string shown(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

using S = RunSpec;
using Getter = std::function<double(const RunSpec&)>;
using Setter = std::function<void(RunSpec&, double)>;

// The table under construction; each helper declares one row.
class Rows {
 public:
  // A system variable with its mirrors in other units.
  void system(std::string name, std::string unit, ValueKind kind, std::string description, Getter get, Setter set,
              std::vector<std::string> mirrors = {}) {
    std::vector<std::string> writes{name};
    writes.insert(writes.end(), mirrors.begin(), mirrors.end());
    rows_.push_back({std::move(name), std::move(unit), kind, std::move(description), std::move(get), std::move(set),
                     Scope::system, std::move(writes)});
  }
  // A double on the spec, read and written as is; `field` is a generic lambda giving a reference
  // to it from a const or a mutable spec.
  template <class Field>
  void real(std::string name, std::string unit, std::string description, Field field,
            std::vector<std::string> mirrors = {}) {
    system(std::move(name), std::move(unit), ValueKind::real, std::move(description),
           [field](const S& s) { return double{field(s)}; }, [field](S& s, double v) { field(s) = v; },
           std::move(mirrors));
  }
  // An angle kept in radians by the library and declared in degrees by the FMU.
  template <class Field>
  void degrees(std::string name, std::string description, Field field) {
    system(std::move(name), "deg", ValueKind::real, std::move(description),
           [field](const S& s) { return field(s) / kDegree; }, [field](S& s, double v) { field(s) = v * kDegree; });
  }
  // A geometric field of the plant that the contact or the controller keep a copy of.
  template <class Field>
  void geometry(std::string name, std::string unit, std::string description, Field field,
                std::vector<std::string> mirrors) {
    system(std::move(name), std::move(unit), ValueKind::real, std::move(description),
           [field](const S& s) { return double{field(s)}; },
           [field](S& s, double v) {
             field(s) = v;
             s.scenario.propagate_geometry();
           },
           std::move(mirrors));
  }
  // An enum or bool of the libraries declared by the FMU as the integer 0 or 1; `field` as for real().
  template <class Field>
  void choice(std::string name, std::string description, Field field, std::string requirement = "0 or 1") {
    const std::string checked = name;
    system(std::move(name), "", ValueKind::integer, std::move(description),
           [field](const S& s) { return static_cast<double>(field(s)); },
           [field, checked, requirement](S& s, double v) {
             if (v != 0.0 && v != 1.0) throw FieldError(checked, requirement, v);
             using Value = std::remove_reference_t<decltype(field(s))>;
             field(s) = static_cast<Value>(static_cast<int>(v));
           });
  }
  template <class Field>
  void run(std::string name, std::string unit, std::string description, Field field) {
    rows_.push_back({std::move(name), std::move(unit), ValueKind::real, std::move(description),
                     [field](const S& s) { return double{field(s)}; }, [field](S& s, double v) { field(s) = v; },
                     Scope::run, {}});
  }
  void alias(std::string name, std::string unit, std::string description, Getter get, Setter set,
             std::vector<std::string> expansion) {
    rows_.push_back({std::move(name), std::move(unit), ValueKind::real, std::move(description), std::move(get),
                     std::move(set), Scope::alias, std::move(expansion)});
  }
  std::vector<Parameter> take() { return std::move(rows_); }

 private:
  std::vector<Parameter> rows_;
};

std::string arm_name(int k) { return "arm" + std::to_string(k + 1); }
std::string link_name(int j) { return "link" + std::to_string(j + 1); }

struct LinkField {
  const char* name;
  const char* unit;
  const char* what;
  double plant::LinkParameters::*member;
};
constexpr LinkField kLinkFields[] = {
    {"mass", "kg", "mass", &plant::LinkParameters::mass},
    {"inertia", "kg.m2", "inertia about its centre of mass", &plant::LinkParameters::inertia},
    {"length", "m", "length (link 3: joint to tip-sphere centre)", &plant::LinkParameters::length},
    {"com_ratio", "", "centre of mass at com_ratio * length from the proximal joint",
     &plant::LinkParameters::com_ratio},
};

// Robot (Table 1, docs/MODEL.md §2): declared by the plant and the controller alike.
void add_robot_rows(Rows& rows) {
  const auto both = [](const std::string& variable) {
    return std::vector<std::string>{"controller." + variable};
  };
  rows.real("plant.base.mass", "kg", "base mass (Table 1)", [](auto& s) -> auto& { return s.scenario.plant.base.mass; },
            both("base.mass"));
  rows.real("plant.base.inertia", "kg.m2", "base inertia (Table 1)",
            [](auto& s) -> auto& { return s.scenario.plant.base.inertia; }, both("base.inertia"));
  rows.geometry("plant.base.width", "m", "base rectangle along base x (also the contact's)",
                [](auto& s) -> auto& { return s.scenario.plant.base.width; },
                {"controller.base.width", "contact.base.width"});
  rows.geometry("plant.base.depth", "m", "base rectangle along base y (also the contact's)",
                [](auto& s) -> auto& { return s.scenario.plant.base.depth; },
                {"controller.base.depth", "contact.base.depth"});
  for (int k = 0; k < plant::kArms; ++k) {
    const std::string arm = arm_name(k);
    for (int j = 0; j < plant::kLinksPerArm; ++j) {
      for (const LinkField& f : kLinkFields) {
        const auto member = f.member;
        const std::string variable = arm + "." + link_name(j) + "." + f.name;
        rows.system("plant." + variable, f.unit, ValueKind::real,
                    arm + " " + link_name(j) + " " + f.what + " (Table 1)",
                    [k, j, member](const S& s) { return s.scenario.plant.arms[k].links[j].*member; },
                    [k, j, member](S& s, double v) { s.scenario.plant.arms[k].links[j].*member = v; },
                    both(variable));
      }
    }
    rows.real("plant." + arm + ".shoulder_x", "m", arm + " shoulder x in the base frame",
              [k](auto& s) -> auto& { return s.scenario.plant.arms[k].shoulder.x(); }, both(arm + ".shoulder_x"));
    rows.real("plant." + arm + ".shoulder_y", "m", arm + " shoulder y in the base frame",
              [k](auto& s) -> auto& { return s.scenario.plant.arms[k].shoulder.y(); }, both(arm + ".shoulder_y"));
  }
  rows.geometry("plant.tip.radius", "m", "hand-tip sphere radius d/2 (also the contact's)",
                [](auto& s) -> auto& { return s.scenario.plant.tip_radius; },
                {"controller.tip.radius", "contact.contact.tip_radius"});
  rows.real("plant.target.mass", "kg", "target mass (Table 1)", [](auto& s) -> auto& { return s.scenario.plant.target.mass; });
  rows.real("plant.target.inertia", "kg.m2", "target inertia (Table 1, docs/MODEL.md §1.5)",
            [](auto& s) -> auto& { return s.scenario.plant.target.inertia; });
  rows.geometry("plant.target.radius", "m", "target radius (Table 1; also the contact's and the tracking's)",
                [](auto& s) -> auto& { return s.scenario.plant.target.radius; },
                {"controller.target.radius", "contact.contact.target_radius"});
}

// The plant's state at t = 0 (plant::InitialConditions; defaults Table 2).
void add_initial_rows(Rows& rows) {
  rows.real("plant.init.approach_speed", "m/s",
            "V_h of the plant's initial state: derives the joint and base rates (then 0); see V_h",
            [](auto& s) -> auto& { return s.scenario.initial.approach_speed; });
  static constexpr const char* kPose[] = {"x", "y", "theta"};
  static constexpr const char* kRate[] = {"vx", "vy", "omega"};
  static constexpr const char* kPoseUnit[] = {"m", "m", "rad"};
  static constexpr const char* kRateUnit[] = {"m/s", "m/s", "rad/s"};
  for (int i = 0; i < 3; ++i) {
    rows.real(std::string("plant.init.base.") + kPose[i], kPoseUnit[i], std::string("base ") + kPose[i] + " at t = 0",
              [i](auto& s) -> auto& { return s.scenario.initial.base_pose[i]; });
  }
  for (int i = 0; i < 3; ++i) {
    rows.real(std::string("plant.init.base.") + kRate[i], kRateUnit[i],
              std::string("base ") + kRate[i] + " at t = 0 (needs plant.init.approach_speed = 0)",
              [i](auto& s) -> auto& { return s.scenario.initial.base_rate[i]; });
  }
  for (int k = 0; k < plant::kArms; ++k) {
    for (int j = 0; j < plant::kLinksPerArm; ++j) {
      const int i = plant::kLinksPerArm * k + j;
      const std::string joint = arm_name(k) + " joint " + std::to_string(j + 1);
      const std::string index = "[" + std::to_string(j + 1) + "]";
      rows.real("plant.init." + arm_name(k) + ".q" + index, "rad", joint + " angle at t = 0 (Table 2)",
                [i](auto& s) -> auto& { return s.scenario.initial.joint_angles[i]; });
      rows.real("plant.init." + arm_name(k) + ".qd" + index, "rad/s",
                joint + " rate at t = 0 (needs plant.init.approach_speed = 0)",
                [i](auto& s) -> auto& { return s.scenario.initial.joint_rates[i]; });
    }
  }
  rows.real("plant.init.target.dx", "m", "target x offset from the midpoint between the tips",
            [](auto& s) -> auto& { return s.scenario.initial.target_offset.x(); });
  rows.real("plant.init.target.dy", "m", "target y offset from the midpoint between the tips",
            [](auto& s) -> auto& { return s.scenario.initial.target_offset.y(); });
  rows.real("plant.init.target.theta", "rad", "target angle at t = 0",
            [](auto& s) -> auto& { return s.scenario.initial.target_angle; });
  rows.real("plant.init.target.vx", "m/s", "target x velocity at t = 0",
            [](auto& s) -> auto& { return s.scenario.initial.target_velocity.x(); });
  rows.real("plant.init.target.vy", "m/s", "target y velocity at t = 0",
            [](auto& s) -> auto& { return s.scenario.initial.target_velocity.y(); });
  rows.real("plant.init.target.omega", "rad/s", "omega_t at t = 0 (Table 2)",
            [](auto& s) -> auto& { return s.scenario.initial.target_spin; });
}

void add_solver_rows(Rows& rows) {
  rows.system("plant.solver.method", "", ValueKind::integer, "0 CVODE Adams, 1 CVODE BDF, 2 ARKODE ERK",
              [](const S& s) { return static_cast<double>(s.scenario.integrator.method); },
              [](S& s, double v) {
                if (v != 0.0 && v != 1.0 && v != 2.0) throw FieldError("plant.solver.method", "0, 1 or 2", v);
                s.scenario.integrator.method = static_cast<plant::IntegratorMethod>(static_cast<int>(v));
              });
  rows.real("plant.solver.rtol", "", "relative tolerance",
            [](auto& s) -> auto& { return s.scenario.integrator.relative_tolerance; });
  rows.real("plant.solver.atol", "", "absolute tolerance",
            [](auto& s) -> auto& { return s.scenario.integrator.absolute_tolerance; });
  rows.system("plant.solver.max_steps", "", ValueKind::integer, "internal steps per communication step",
              [](const S& s) { return static_cast<double>(s.scenario.integrator.max_internal_steps); },
              [](S& s, double v) { s.scenario.integrator.max_internal_steps = static_cast<long>(v); });
  rows.system("plant.solver.order", "", ValueKind::integer, "method order, 0: the method's default (ERK: Bogacki-Shampine 3(2))",
              [](const S& s) { return static_cast<double>(s.scenario.integrator.order); },
              [](S& s, double v) { s.scenario.integrator.order = static_cast<int>(v); });
}

// Control (Sec. 4, Table 2).
void add_control_rows(Rows& rows) {
  rows.degrees("controller.control.tracking_angle", "theta_h, the hand's path against the target's (Sec. 6)",
               [](auto& s) -> auto& { return s.scenario.control.tracking.tracking_angle; });
  rows.real("controller.control.speed_ratio", "", "K_h, hand speed over the target's (Eq. 19)",
            [](auto& s) -> auto& { return s.scenario.control.tracking.speed_ratio; });
  rows.real("controller.control.approach_speed", "m/s", "V_h of the approach command (Sec. 4.2 (1)); see V_h",
            [](auto& s) -> auto& { return s.scenario.control.approach_speed; });
  rows.degrees("controller.control.contact_angle", "theta_p, the aimed point on the target surface (Eq. 11)",
               [](auto& s) -> auto& { return s.scenario.control.tracking.contact_angle; });
  rows.real("controller.control.confluence_offset", "m",
            "confluence point moved out by this (r_s: arrive touching, docs/MODEL.md §4)",
            [](auto& s) -> auto& { return s.scenario.control.tracking.confluence_offset; });
  rows.choice("controller.control.tracking_sense",
              "1: of the two paths at theta_h, the one whose confluence point the target reaches first; 0: +theta_h for both arms",
              [](auto& s) -> auto& { return s.scenario.control.tracking.sense; });
  rows.choice("controller.control.rest_at_approach_speed", "1: a target at rest is approached at V_h; 0: at rest_speed",
              [](auto& s) -> auto& { return s.scenario.control.rest_at_approach_speed; });
  rows.real("controller.control.rest_speed", "m/s", "hand speed towards x_p while the target is at rest",
            [](auto& s) -> auto& { return s.scenario.control.tracking.rest_speed; });
  rows.real("controller.control.rest_velocity", "m/s", "target speed below which the target counts as at rest",
            [](auto& s) -> auto& { return s.scenario.control.tracking.rest_velocity; });
  rows.real("controller.control.max_hand_speed", "m/s", "cap on the tracking speed of Eq. (19)",
            [](auto& s) -> auto& { return s.scenario.control.tracking.max_hand_speed; });
  rows.real("controller.control.joint_rate_gain", "N.m.s/rad", "joint servo: tau = gain * (phidot_d - phidot)",
            [](auto& s) -> auto& { return s.scenario.control.joint_rate_gain; });
  rows.real("controller.control.hold_stiffness", "N.m/rad", "a held arm's joint stiffness about its still-hand reference (0: rate servo alone)",
            [](auto& s) -> auto& { return s.scenario.control.hold_stiffness; });
  rows.real("controller.control.hold_engage_speed", "m/s", "a held arm's stiffness engages once its hand is slower than this (0: at once)",
            [](auto& s) -> auto& { return s.scenario.control.hold_engage_speed; });
  rows.real("controller.control.max_joint_torque", "N.m", "joint torque saturation",
            [](auto& s) -> auto& { return s.scenario.control.max_joint_torque; });
  rows.real("controller.control.singularity_damping", "m", "damped least squares lambda at manipulability 0",
            [](auto& s) -> auto& { return s.scenario.control.singularity_damping; });
  rows.real("controller.control.manipulability_threshold", "m2", "manipulability below which the damping ramps in",
            [](auto& s) -> auto& { return s.scenario.control.manipulability_threshold; });
}

// The capture (docs/MODEL.md §5.4): the controller's grasp, which the outcome rules share.
void add_capture_rows(Rows& rows) {
  rows.choice("controller.capture.rule",
              "1: a held grasp (both contacts held, the target at rest on the robot); 0: both hands touch in one step",
              [](auto& s) -> auto& { return s.scenario.control.grasp.rule; });
  rows.choice("controller.capture.grasp_frame", "both hands touching: they close in relative to 1 the robot, 0 the target",
              [](auto& s) -> auto& { return s.scenario.control.grasp.frame; });
  rows.real("controller.capture.longest_impact", "s", "an impact lasting this long is over even if the overlap remains (0: off)",
            [](auto& s) -> auto& { return s.scenario.control.impact.longest_impact; });
  rows.real("controller.capture.release_time", "s", "a contact reopening within this time is the same impact (0: off)",
            [](auto& s) -> auto& { return s.scenario.control.impact.release_time; });
  rows.real("controller.capture.hold_time", "s", "both contacts held at least this long (longer than one impact)",
            [](auto& s) -> auto& { return s.scenario.control.grasp.hold_time; });
  rows.real("controller.capture.squeeze_speed", "m/s", "both hands touching: each closes in on the target at this speed",
            [](auto& s) -> auto& { return s.scenario.control.grasp.squeeze_speed; });
  rows.real("controller.capture.max_relative_speed", "m/s", "held: target velocity relative to the base below this",
            [](auto& s) -> auto& { return s.scenario.control.grasp.max_relative_speed; });
  rows.real("controller.capture.max_relative_spin", "rad/s", "held: target spin relative to the base below this",
            [](auto& s) -> auto& { return s.scenario.control.grasp.max_relative_spin; });
}

// Contact (Sec. 3).
void add_contact_rows(Rows& rows) {
  rows.real("contact.contact.stiffness", "N/m", "k_p (Eq. 3)", [](auto& s) -> auto& { return s.scenario.contact.stiffness; });
  rows.real("contact.contact.damping", "N.s/m", "c_p (Eq. 3)", [](auto& s) -> auto& { return s.scenario.contact.damping; });
  rows.real("contact.contact.friction", "", "mu, Coulomb (Eqs. 5-6)", [](auto& s) -> auto& { return s.scenario.contact.friction; });
  rows.choice("contact.contact.normal_law", "0: F_n = max(0, k delta + c delta_dot) (docs/MODEL.md §3); 1: Eq. (3) as printed",
              [](auto& s) -> auto& { return s.scenario.contact.normal_law; }, "0 (clamped) or 1 (literal)");
  rows.real("contact.contact.friction_regularisation", "m/s", "> 0: sgn(v) replaced by tanh(v / this)",
            [](auto& s) -> auto& { return s.scenario.contact.friction_regularisation; });
}

void add_run_rows(Rows& rows) {
  rows.run("run.step", "s", "communication step", [](auto& s) -> auto& { return s.scenario.communication_step; });
  rows.run("run.contact_step", "s", "> 0: sub-steps of at most this length while a hand is in contact (both engines)",
           [](auto& s) -> auto& { return s.scenario.contact_step; });
  rows.run("run.end_time", "s", "no capture by then: escape (docs/MODEL.md §5)",
           [](auto& s) -> auto& { return s.options.rules.end_time; });
  rows.run("run.reach_limit", "m", "target centre to base centre beyond this: escape",
           [](auto& s) -> auto& { return s.options.rules.reach_limit; });
  rows.run("run.singular_elbow_sine", "", "|sin phi_2| below this: the arm is singular, escape",
           [](auto& s) -> auto& { return s.options.rules.singular_elbow_sine; });
}

void add_aliases(Rows& rows) {
  rows.alias("V_h", "m/s", "the paper's V_h: the plant's initial hand speed and the approach command (Table 2)",
             [](const S& s) { return s.scenario.control.approach_speed; },
             [](S& s, double v) {
               s.scenario.control.approach_speed = v;
               s.scenario.initial.approach_speed = v;
             },
             {"plant.init.approach_speed", "controller.control.approach_speed"});
  // The arms are mirror images (docs/MODEL.md §1.4): a grid axis moves both.
  for (int j = 0; j < plant::kLinksPerArm; ++j) {
    for (const LinkField& f : kLinkFields) {
      const auto member = f.member;
      std::vector<std::string> expansion;
      for (int k = 0; k < plant::kArms; ++k) expansion.push_back("plant." + arm_name(k) + "." + link_name(j) + "." + f.name);
      rows.alias("both_arms." + link_name(j) + "." + f.name, f.unit,
                 "both arms, " + link_name(j) + " " + f.what + " (Table 1; reads arm 1)",
                 [j, member](const S& s) { return s.scenario.plant.arms[0].links[j].*member; },
                 [j, member](S& s, double v) {
                   for (auto& arm : s.scenario.plant.arms) arm.links[j].*member = v;
                 },
                 std::move(expansion));
    }
  }
}

std::vector<Parameter> capture_parameters() {
  Rows rows;
  add_control_rows(rows);
  add_capture_rows(rows);
  add_contact_rows(rows);
  add_robot_rows(rows);
  add_initial_rows(rows);
  add_solver_rows(rows);
  add_run_rows(rows);
  add_aliases(rows);
  return rows.take();
}

// The names of the release before the system's own names, and what they are now.
struct Renamed {
  std::string_view old_name;
  std::string_view new_name;
};
constexpr Renamed kRenamed[] = {
    {"control.tracking_angle", "controller.control.tracking_angle"},
    {"control.speed_ratio", "controller.control.speed_ratio"},
    {"control.approach_speed", "V_h"},
    {"control.contact_angle", "controller.control.contact_angle"},
    {"control.confluence_offset", "controller.control.confluence_offset"},
    {"control.rest_speed", "controller.control.rest_speed"},
    {"control.rest_velocity", "controller.control.rest_velocity"},
    {"control.max_hand_speed", "controller.control.max_hand_speed"},
    {"control.joint_rate_gain", "controller.control.joint_rate_gain"},
    {"control.max_joint_torque", "controller.control.max_joint_torque"},
    {"control.singularity_damping", "controller.control.singularity_damping"},
    {"control.manipulability_threshold", "controller.control.manipulability_threshold"},
    {"contact.stiffness", "contact.contact.stiffness"},
    {"contact.damping", "contact.contact.damping"},
    {"contact.friction", "contact.contact.friction"},
    {"contact.clamped", "contact.contact.normal_law (0 = clamped, 1 = literal)"},
    {"contact.friction_regularisation", "contact.contact.friction_regularisation"},
    {"target.mass", "plant.target.mass"},
    {"target.inertia", "plant.target.inertia"},
    {"target.radius", "plant.target.radius"},
    {"target.spin", "plant.init.target.omega"},
    {"target.vx", "plant.init.target.vx"},
    {"target.vy", "plant.init.target.vy"},
    {"target.dx", "plant.init.target.dx"},
    {"target.dy", "plant.init.target.dy"},
    {"plant.tip_radius", "plant.tip.radius"},
    {"plant.link1.mass", "both_arms.link1.mass"},
    {"plant.link2.mass", "both_arms.link2.mass"},
    {"plant.link3.mass", "both_arms.link3.mass"},
    {"plant.link1.length", "both_arms.link1.length"},
    {"plant.link2.length", "both_arms.link2.length"},
    {"plant.link3.length", "both_arms.link3.length"},
    {"plant.link3.com_ratio", "both_arms.link3.com_ratio"},
    {"integrator.method", "plant.solver.method"},
    {"integrator.rtol", "plant.solver.rtol"},
    {"integrator.atol", "plant.solver.atol"},
    {"integrator.max_steps", "plant.solver.max_steps"},
    {"integrator.order", "plant.solver.order"},
    {"step", "run.step"},
    {"contact_step", "run.contact_step"},
    {"end_time", "run.end_time"},
    {"rules.reach_limit", "run.reach_limit"},
    {"rules.singular_elbow_sine", "run.singular_elbow_sine"},
};

std::string_view trim(std::string_view text) {
  const auto begin = text.find_first_not_of(" \t");
  if (begin == std::string_view::npos) return {};
  const auto end = text.find_last_not_of(" \t");
  return text.substr(begin, end + 1 - begin);
}

}  // namespace

std::optional<std::string> common_variable(const Parameter& a, const Parameter& b) {
  if (&a == &b) return a.name;
  // A run parameter writes no system variable: it is its own.
  const std::vector<std::string> own_a{a.name}, own_b{b.name};
  const auto& left = a.writes.empty() ? own_a : a.writes;
  const auto& right = b.writes.empty() ? own_b : b.writes;
  for (const std::string& x : left) {
    if (std::find(right.begin(), right.end(), x) != right.end()) return x;
  }
  return std::nullopt;
}

ParameterTable::ParameterTable(std::vector<Parameter> parameters) : parameters_(std::move(parameters)) {}

const Parameter* ParameterTable::find(std::string_view name) const noexcept {
  for (const Parameter& p : parameters_) {
    if (p.name == name) return &p;
  }
  for (const Parameter& p : parameters_) {
    if (p.scope != Scope::system) continue;
    for (const std::string& mirror : p.writes) {
      if (mirror == name) return &p;
    }
  }
  return nullptr;
}

const Parameter& ParameterTable::at(std::string_view name) const {
  if (const Parameter* p = find(name)) return *p;
  for (const Renamed& r : kRenamed) {
    if (r.old_name == name) {
      throw std::invalid_argument("parameter \"" + std::string(name) + "\" is now " + std::string(r.new_name) +
                                  " (names are the capture system's: dualcap sweep --list-parameters)");
    }
  }
  std::string known;
  for (const Parameter& p : parameters_) known += (known.empty() ? "" : ", ") + p.name;
  throw std::invalid_argument("unknown parameter \"" + std::string(name) + "\" (known: " + known + ")");
}

std::string ParameterTable::listing(const RunSpec& defaults) const {
  std::string text;
  char line[512];
  std::snprintf(line, sizeof line, "%-44s %-10s %-8s %-14s %s\n", "name", "unit", "kind", "value", "description");
  text += line;
  for (const Parameter& p : parameters_) {
    const char* kind = p.kind == ValueKind::real ? "real" : p.kind == ValueKind::integer ? "integer" : "boolean";
    char value[32];
    std::snprintf(value, sizeof value, "%.10g", p.get(defaults));
    std::snprintf(line, sizeof line, "%-44s %-10s %-8s %-14s %s\n", p.name.c_str(), p.unit.empty() ? "1" : p.unit.c_str(),
                  kind, value, p.description.c_str());
    text += line;
    const bool mirrored = p.scope == Scope::system && p.writes.size() > 1;
    if (!mirrored && p.scope != Scope::alias) continue;
    std::string also;
    for (std::size_t i = p.scope == Scope::alias ? 0 : 1; i < p.writes.size(); ++i) also += " " + p.writes[i];
    text += std::string(46, ' ') + (p.scope == Scope::alias ? "alias of:" : "also sets:") + also + "\n";
  }
  return text;
}

const ParameterTable& parameter_table() {
  static const ParameterTable table(capture_parameters());
  return table;
}

void check_kind(const Parameter& parameter, double value) {
  if (!std::isfinite(value)) {
    throw std::invalid_argument(parameter.name + ": " + shown(value) + " is not a finite number");
  }
  if (parameter.kind == ValueKind::integer &&
      (value != std::round(value) || std::abs(value) > static_cast<double>(std::numeric_limits<int>::max()))) {
    throw std::invalid_argument(parameter.name + ": " + shown(value) + " is not a whole number");
  }
  if (parameter.kind == ValueKind::boolean && value != 0.0 && value != 1.0) {
    throw std::invalid_argument(parameter.name + ": " + shown(value) + " is not a boolean (0 or 1)");
  }
}

double parse_value(const Parameter& parameter, std::string_view text) {
  const std::string_view word = trim(text);
  if (parameter.kind == ValueKind::boolean) {
    if (word == "true") return 1.0;
    if (word == "false") return 0.0;
  }
  double value = 0.0;
  const char* end = word.data() + word.size();
  // std::from_chars: locale-independent, and the whole word must be the number.
  const auto [ptr, error] = std::from_chars(word.data(), end, value);
  if (word.empty() || error != std::errc() || ptr != end) {
    throw std::invalid_argument(parameter.name + ": \"" + std::string(text) + "\" is not a number");
  }
  check_kind(parameter, value);
  return value;
}

Assignment parse_assignment(std::string_view text) {
  const auto split = master::model::split_assignment(text);
  if (!split) throw std::invalid_argument("\"" + std::string(text) + "\" is not NAME=VALUE");
  const Parameter& parameter = parameter_table().at(split->name);
  return {&parameter, parse_value(parameter, split->value)};
}

std::vector<Assignment> parse_assignments(std::span<const std::string> texts) {
  std::vector<Assignment> assignments;
  for (std::size_t i = 0; i < texts.size(); ++i) {
    Assignment next = parse_assignment(texts[i]);
    for (std::size_t k = 0; k < assignments.size(); ++k) {
      if (const auto variable = common_variable(*assignments[k].parameter, *next.parameter)) {
        throw std::invalid_argument("\"" + texts[k] + "\" and \"" + texts[i] + "\" both set " + *variable +
                                    ": give each value once");
      }
    }
    assignments.push_back(next);
  }
  return assignments;
}

void apply(RunSpec& spec, std::span<const Assignment> assignments) {
  for (const Assignment& a : assignments) a.parameter->set(spec, a.value);
}

}  // namespace dualcap::sweep
