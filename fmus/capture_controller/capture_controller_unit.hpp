// CaptureController: the controller library (Sec. 4, Eqs. 10-22; capture sequence Sec. 4.2)
// as an FMI 2.0 Co-Simulation unit. Discrete-time: each fmi2DoStep samples the robot state,
// the target state and the contact flags set before it, advances the capture sequence and
// holds the joint torques over the step. The sequence state is part of the FMU state.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "dualcap/controller/capture_controller.hpp"
#include "field_unit.hpp"

namespace dualcap::fmus {

class CaptureControllerUnit final : public FieldUnit {
 public:
  CaptureControllerUnit();

  void setup_experiment(const fmu::Experiment& e) override { experiment_start_ = e.start_time; }
  void update_initial_outputs() override;
  void exit_initialization() override;
  fmu::StepOutcome do_step(double time, double step) override;
  void reset() override;
  void capture_internal_state() override;
  void restore_internal_state() override;

 private:
  struct Internal {  // controller::SequenceState without padding
    std::int64_t built = 0;
    std::int64_t phase = 0, tracking_arm = -1, last_contact_arm = -1;
    std::array<std::int64_t, 2> impacts{};
    std::int64_t grasp_holding = 0, grasp_confirmed = 0, failed_grasps = 0;
    double grasp_since = 0.0;
    std::array<std::int64_t, 2> touching{}, impact_over{};
    std::array<double, 2> touch_since{}, open_since{};
    std::array<std::int64_t, 2> held{}, engaged{};  // controller::HoldState
    std::array<double, 6> hold_reference{}, hold_rate_command{};
    double hold_time = 0.0;
  };

  void read_parameters();  // the parameter variables into plant_ and control_
  void sample_inputs(double time);
  void publish(const controller::ControllerOutputs& out);
  void build();

  // Parameters, and what they were read into at initialization
  DeclaredFields<controller::ControllerParameters> control_fields_;
  DeclaredFields<plant::PlantParameters> robot_fields_;
  controller::ControllerParameters control_;
  plant::PlantParameters plant_;
  // Inputs
  std::array<double, 6> base_{};  // x, y, theta, vx, vy, omega
  std::array<std::array<double, plant::kLinksPerArm>, plant::kArms> q_{}, qd_{};
  std::array<double, 6> target_{};
  std::array<bool, 2> contact_{};
  // Outputs
  std::array<std::array<double, plant::kLinksPerArm>, plant::kArms> tau_{}, qd_cmd_{};
  int phase_ = 0, tracking_arm_ = 0, failed_grasps_ = 0;
  std::array<int, 2> impacts_{};
  bool captured_ = false;
  std::array<double, 2> manipulability_{}, effective_manipulability_{};
  double confluence_x_ = 0, confluence_y_ = 0;
  std::array<std::array<double, 2>, 2> hand_cmd_{};

  double experiment_start_ = 0.0;  // the time of the initial outputs (the grasp's clock)
  std::optional<controller::CaptureController> controller_;
  controller::ControllerInputs in_;
  Internal internal_{};
};

}  // namespace dualcap::fmus
