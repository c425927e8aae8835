#include "impact_contact.hpp"

#include <numbers>

#include "dualcap/contact/parameter_fields.hpp"

namespace dualcap::fmus {

using fmu::ValueReference;
using fmu::Variability;

namespace {

// Table 2 geometry (docs/MODEL.md §2) as input start values, so the unit alone starts apart.
constexpr double kTipX = 0.2452, kTipY = 0.3365;

}  // namespace

ImpactContact::ImpactContact()
    : FieldUnit({.model_name = "ImpactContact",
             .model_identifier = "ImpactContact",
             .description = "Spring-damper normal force and Coulomb friction between the two hand-tip "
                            "spheres and the target (Eqs. 2-9), and the target-base distance; sampled "
                            "at the start of each step and held over it",
             .default_experiment = {.start_time = 0.0, .stop_time = 30.0, .tolerance = 1e-8,
                                    .step_size = 1e-3}}) {
  contact_fields_ = declare(contact::contact_parameter_fields(), contact::ContactParameters{});
  base_fields_ = declare(contact::base_geometry_fields(), contact::BaseGeometry{});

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

void ImpactContact::read_parameters() {
  params_ = {};
  read(contact_fields_, params_);
  params_.validate();
  base_geometry_ = {};
  read(base_fields_, base_geometry_);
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
                                                 target.position, params_.target_radius);
}

void ImpactContact::update_initial_outputs() {
  read_parameters();
  evaluate(0.0);
}

void ImpactContact::exit_initialization() { update_initial_outputs(); }

fmu::StepOutcome ImpactContact::do_step(double time, double step) {
  evaluate(time);  // sample at the start of the step; held until the next one
  return fmu::StepOutcome::complete(time + step);
}

}  // namespace dualcap::fmus
