// One run of the capture problem: every parameter the three units take, kept consistent.
#pragma once

#include "dualcap/contact/base_proximity.hpp"
#include "dualcap/contact/tip_contact.hpp"
#include "dualcap/controller/capture_controller.hpp"
#include "dualcap/direct/unit_parameters.hpp"
#include "dualcap/plant/integrator.hpp"

namespace dualcap::direct {

struct Setup {
  plant::PlantParameters plant = plant::PlantParameters::paper();
  plant::IntegratorSettings integrator{};
  contact::ContactParameters contact{};
  contact::BaseGeometry base{};  // the contact's copy of plant.base's rectangle
  controller::ControllerParameters control{};
  // The state at t = 0 (Table 2); its approach_speed is the plant's V_h, which paper() also
  // gives the controller's approach command.
  plant::InitialConditions initial{.target_offset = Vec2(plant::kReadingTargetOffsetX, 0.0)};
  double communication_step = 1e-3;  // s
  // > 0: a finer communication step while either hand is in contact at the communication point;
  // communication_step must be a whole multiple of it. 0: off.
  double contact_step = 0.0;  // s

  // The units' defaults (unit_parameters()' starts).
  static Setup of_defaults();
  // The units' defaults with `settings` applied through the libraries' parameter tables. A copy
  // (UnitParameter::copy_of) must equal what it copies: std::invalid_argument otherwise, and for
  // a name the system does not have. Not validated.
  static Setup of(std::span<const Setting> settings, double communication_step, double contact_step);
  // of(), checked as direct::validate() checks the settings (the refusal named by the parameter).
  static Setup validated(std::span<const Setting> settings, double communication_step, double contact_step);
  // The paper's parameter triple (Sec. 6): theta_h in degrees, K_h, V_h in m/s.
  static Setup paper(double tracking_angle_deg, double speed_ratio, double approach_speed);

  // Geometry that more than one unit needs (tip and target radii, base size) is owned by the
  // plant parameters; this copies it into the contact and controller parameters.
  void propagate_geometry();
  const contact::BaseGeometry& base_geometry() const { return base; }
  void validate() const;  // every part's validate(), plus the step; throws std::invalid_argument
  plant::PlantState initial_state() const { return plant::initial_state(plant, initial); }
};

// A value for every unit parameter, read off `scenario` through the parameter tables.
[[nodiscard]] Settings settings_of(const Setup& scenario);

}  // namespace dualcap::direct
