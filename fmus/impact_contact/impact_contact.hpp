// ImpactContact: the contact library (Eqs. 2-9, target-base distance) as an FMI 2.0
// Co-Simulation unit. Discrete-time: each fmi2DoStep samples the inputs set before it and
// holds the resulting wrenches over the step (docs/MODEL.md §6); the unit has no other state.
#pragma once

#include <array>
#include <string>

#include "dualcap/contact/base_proximity.hpp"
#include "dualcap/contact/tip_contact.hpp"
#include "field_unit.hpp"

namespace dualcap::fmus {

class ImpactContact final : public FieldUnit {
 public:
  ImpactContact();

  void update_initial_outputs() override;
  void exit_initialization() override;
  fmu::StepOutcome do_step(double time, double step) override;
  void reset() override {}

 private:
  struct Body {
    double x = 0, y = 0, theta = 0, vx = 0, vy = 0, omega = 0;
    BodyState2 state() const { return {{x, y}, theta, {vx, vy}, omega}; }
  };
  struct ContactOutputs {
    double fx = 0, fy = 0, mz = 0;
    bool in_contact = false;
    double penetration = 0, normal_force = 0, contact_angle = 0, slip = 0;
  };

  std::array<fmu::ValueReference, 6> declare_body(const std::string& prefix, Body& b,
                                                  const std::string& what);
  void read_parameters();  // the parameter variables into params_ and base_geometry_, validated
  void evaluate(double time);

  // Parameters
  DeclaredFields<contact::ContactParameters> contact_fields_;
  DeclaredFields<contact::BaseGeometry> base_fields_;
  // Inputs
  std::array<Body, 2> tip_;
  Body target_;
  double base_x_ = 0, base_y_ = 0, base_theta_ = 0;
  // Outputs
  std::array<ContactOutputs, 2> contact_;
  double target_fx_ = 0, target_fy_ = 0, target_mz_ = 0, base_distance_ = 0;

  contact::ContactParameters params_;  // read from the variables at initialization
  contact::BaseGeometry base_geometry_;
};

}  // namespace dualcap::fmus
