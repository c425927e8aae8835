#include "impact_contact.hpp"

#include <numbers>

namespace dualcap::fmus {

using fmu::Check;
using fmu::ValueReference;
using fmu::Variability;

namespace {

// Table 2 geometry (docs/MODEL.md §2) as input start values, so the unit alone starts apart.
constexpr double kTipX = 0.2452, kTipY = 0.3365;

}  // namespace

ImpactContact::ImpactContact()
    : Model({.model_name = "ImpactContact",
             .model_identifier = "ImpactContact",
             .description = "Spring-damper normal force and Coulomb friction between the two hand-tip "
                            "spheres and the target (Eqs. 2-9), and the target-base distance; sampled "
                            "at the start of each step and held over it",
             .default_experiment = {.start_time = 0.0, .stop_time = 30.0, .tolerance = 1e-8,
                                    .step_size = 1e-3}}) {
  const contact::ContactParameters d;
  parameter("contact.stiffness", stiffness_, d.stiffness, "N/m", "k_p of the normal spring (Eq. 3)")
      .check(Check::non_negative).library_field("ContactParameters.stiffness");
  parameter("contact.damping", damping_, d.damping, "N.s/m", "c_p of the normal damper (Eq. 3)")
      .check(Check::non_negative).library_field("ContactParameters.damping");
  parameter("contact.friction", friction_, d.friction, "", "Dynamic Coulomb coefficient mu (Eqs. 5-6)")
      .check(Check::non_negative).library_field("ContactParameters.friction");
  parameter("contact.tip_radius", tip_radius_, d.tip_radius, "m", "Radius r_s of the hand-tip spheres")
      .check(Check::positive).library_field("ContactParameters.tip_radius");
  parameter("contact.target_radius", target_radius_, d.target_radius, "m", "Radius r_t of the target")
      .check(Check::positive).library_field("ContactParameters.target_radius");
  parameter("contact.normal_law", normal_law_, static_cast<int>(d.normal_law),
            "0: F_n = max(0, k delta + c delta_dot) (clamped, docs/MODEL.md §3); 1: Eq. (3) as printed")
      .min(0).max(1).library_field("ContactParameters.normal_law");
  parameter("contact.friction_regularisation", regularisation_, d.friction_regularisation, "m/s",
            "> 0 replaces sgn(v) by tanh(v / this) in the friction law; 0 follows the paper")
      .check(Check::non_negative).library_field("ContactParameters.friction_regularisation");
  parameter("base.width", base_geometry_.width, contact::BaseGeometry{}.width, "m",
            "Base width along base x, for the target-base distance")
      .check(Check::positive).library_field("BaseGeometry.width");
  parameter("base.depth", base_geometry_.depth, contact::BaseGeometry{}.depth, "m",
            "Base depth along base y, for the target-base distance")
      .check(Check::positive).library_field("BaseGeometry.depth");

  tip_[0] = {-kTipX, kTipY, 0.0, 0, 0, 0};
  tip_[1] = {kTipX, kTipY, std::numbers::pi, 0, 0, 0};
  target_ = {0.0, kTipY, 0.0, 0, 0, 3.0};
  std::array<std::array<ValueReference, 6>, 2> tip_in{};
  for (int k = 0; k < 2; ++k) {
    tip_in[k] = declare_body("tip" + std::to_string(k + 1), tip_[k],
                             "hand-tip sphere centre " + std::to_string(k + 1) + " (angle: link 3)");
  }
  const auto target_in = declare_body("target", target_, "the target centre of mass");
  const auto bx = input("base.x", base_x_, 0.0, "m", "Base centre of mass x");
  const auto by = input("base.y", base_y_, 0.0, "m", "Base centre of mass y");
  const auto bt = input("base.theta", base_theta_, 0.0, "rad", "Base angle");

  auto discrete = [this](const std::string& name, double& value, const char* unit, const std::string& what) {
    return output(name, value, unit, what).variability(Variability::discrete);
  };
  for (int k = 0; k < 2; ++k) {
    const std::string tip = "tip" + std::to_string(k + 1);
    const std::string n = std::to_string(k + 1);
    ContactOutputs& c = contact_[k];
    discrete(tip + ".fx", c.fx, "N", "Contact force on hand tip " + n + " along x").depends_on(tip_in[k]).depends_on(target_in);
    discrete(tip + ".fy", c.fy, "N", "Contact force on hand tip " + n + " along y").depends_on(tip_in[k]).depends_on(target_in);
    discrete(tip + ".mz", c.mz, "N.m", "Contact moment on hand tip " + n + " about its centre")
        .depends_on(tip_in[k]).depends_on(target_in);
  }
  for (const auto& [name, value, unit, what] :
       {std::tuple{"target.fx", &target_fx_, "N", "Sum of the contact forces on the target along x"},
        std::tuple{"target.fy", &target_fy_, "N", "Sum of the contact forces on the target along y"},
        std::tuple{"target.mz", &target_mz_, "N.m", "Sum of the contact moments on the target about its centre of mass"}}) {
    discrete(name, *value, unit, what).depends_on(tip_in[0]).depends_on(tip_in[1]).depends_on(target_in);
  }
  for (int k = 0; k < 2; ++k) {
    const std::string n = std::to_string(k + 1);
    ContactOutputs& c = contact_[k];
    output("contact" + n, c.in_contact, "Hand tip " + n + " touches the target (penetration > 0)")
        .depends_on(tip_in[k]).depends_on(target_in);
    discrete("penetration" + n, c.penetration, "m", "Penetration delta of tip " + n + " into the target (Eq. 2)")
        .depends_on(tip_in[k]).depends_on(target_in);
    discrete("normal_force" + n, c.normal_force, "N", "Normal force F_n at contact " + n + " (Eq. 3)")
        .depends_on(tip_in[k]).depends_on(target_in);
    discrete("contact_angle" + n, c.contact_angle, "rad",
             "theta_p: direction of contact point " + n + " from the target centre")
        .depends_on(tip_in[k]).depends_on(target_in);
    discrete("slip" + n, c.slip, "m/s", "Sliding velocity v_py of the target relative to tip " + n + " (Eq. 6)")
        .depends_on(tip_in[k]).depends_on(target_in);
  }
  discrete("base_distance", base_distance_, "m",
           "Signed distance from the target surface to the base rectangle (<= 0: touching)")
      .depends_on({bx, by, bt, target_in[0], target_in[1]});
}

std::array<ValueReference, 6> ImpactContact::declare_body(const std::string& prefix, Body& b,
                                                          const std::string& what) {
  return {input(prefix + ".x", b.x, b.x, "m", "Position x of " + what),
          input(prefix + ".y", b.y, b.y, "m", "Position y of " + what),
          input(prefix + ".theta", b.theta, b.theta, "rad", "Angle of " + what),
          input(prefix + ".vx", b.vx, b.vx, "m/s", "Velocity x of " + what),
          input(prefix + ".vy", b.vy, b.vy, "m/s", "Velocity y of " + what),
          input(prefix + ".omega", b.omega, b.omega, "rad/s", "Angular velocity of " + what)};
}

contact::ContactParameters ImpactContact::contact_parameters() const {
  contact::ContactParameters p;
  p.stiffness = stiffness_;
  p.damping = damping_;
  p.friction = friction_;
  p.tip_radius = tip_radius_;
  p.target_radius = target_radius_;
  p.normal_law = normal_law_ == 1 ? contact::NormalLaw::literal : contact::NormalLaw::clamped;
  p.friction_regularisation = regularisation_;
  return p;
}

void ImpactContact::validate() const {
  contact_parameters().validate();
  base_geometry_.validate();
}

void ImpactContact::evaluate(double time) {
  const BodyState2 target = target_.state();
  Wrench2 on_target;
  for (int k = 0; k < 2; ++k) {
    const contact::ContactResult r = contact::evaluate_tip_contact(params_, tip_[k].state(), target);  // Eqs. (2)-(9)
    ContactOutputs& c = contact_[k];
    if (r.in_contact != c.in_contact && logging(fmu::LogCategory::events)) {
      log(fmu::LogCategory::events, std::string(r.in_contact ? "contact " : "separation ") +
                                        std::to_string(k + 1) + " at t = " + std::to_string(time));
    }
    c = {r.on_tip.force.x(), r.on_tip.force.y(), r.on_tip.moment, r.in_contact,
         r.penetration, r.normal_force, r.contact_angle, r.slip_velocity};
    on_target.force += r.on_target.force;
    on_target.moment += r.on_target.moment;
  }
  target_fx_ = on_target.force.x();
  target_fy_ = on_target.force.y();
  target_mz_ = on_target.moment;
  base_distance_ = contact::target_base_distance(base_geometry_, {base_x_, base_y_}, base_theta_,
                                                 target.position, target_radius_);
}

void ImpactContact::update_initial_outputs() {
  validate();
  params_ = contact_parameters();
  evaluate(0.0);
}

void ImpactContact::exit_initialization() { update_initial_outputs(); }

fmu::StepOutcome ImpactContact::do_step(double time, double step) {
  evaluate(time);  // sample at the start of the step; held until the next one
  return fmu::StepOutcome::complete(time + step);
}

}  // namespace dualcap::fmus
