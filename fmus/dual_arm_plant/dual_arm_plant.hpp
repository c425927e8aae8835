// DualArmPlant: the plant library (robot + target, Eq. 1, SUNDIALS) as an FMI 2.0
// Co-Simulation unit. Integrates over each communication step with the inputs held; outputs
// are functions of the state only (no direct feedthrough).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "dualcap/plant/integrator.hpp"
#include "field_unit.hpp"

namespace dualcap::fmus {

class DualArmPlant final : public FieldUnit {
 public:
  DualArmPlant();

  void setup_experiment(const fmu::Experiment& e) override { experiment_ = e; }
  void update_initial_outputs() override;
  void exit_initialization() override;
  fmu::StepOutcome do_step(double time, double step) override;
  void reset() override;
  void capture_internal_state() override;
  void restore_internal_state() override;

 private:
  struct BodyOutputs {
    double x = 0, y = 0, theta = 0, vx = 0, vy = 0, omega = 0;
  };
  struct Outputs {
    BodyOutputs base;
    std::array<std::array<double, plant::kLinksPerArm>, plant::kArms> q{}, qd{};
    std::array<BodyOutputs, plant::kArms> tip;
    BodyOutputs target;
    double robot_px = 0, robot_py = 0, robot_l = 0;
    double target_px = 0, target_py = 0, target_l = 0;
    double robot_energy = 0, target_energy = 0;
  };
  // The FMU state beyond the variables: the integrator snapshot, as plain doubles.
  struct Internal {
    std::int64_t built = 0;  // 1 once initialized: the integrator exists
    double time = 0.0;
    std::array<double, plant::kPlantDof> q{}, qdot{};
    std::array<double, plant::kArmDof> joint_torque{};
    std::array<double, 3 * plant::kArms> tip_wrench{};
    std::array<double, 3> target_wrench{};
    double next_step_hint = 0.0;
  };

  void declare_body(const std::string& prefix, BodyOutputs& b, const std::string& what);
  void read_parameters();  // the parameter variables into params_, init_ and settings_
  plant::PlantState initial_state() const;
  // kin: the model evaluated at state (PlantIntegrator::kinematics() after a step).
  void publish(const plant::RobotModel& model, const plant::PlantState& state,
               const plant::RobotKinematics& kin);
  void build_integrator();
  std::vector<double> parameter_values() const;

  // Variables
  DeclaredFields<plant::PlantParameters> robot_, target_inertia_;
  DeclaredFields<plant::InitialConditions> initial_;
  DeclaredFields<plant::IntegratorSettings> solver_;
  plant::PlantInputs inputs_;
  Outputs out_;

  // The parameters as read at initialization (read_parameters())
  plant::PlantParameters params_;
  plant::InitialConditions init_;
  plant::IntegratorSettings settings_;

  fmu::Experiment experiment_;
  std::optional<plant::PlantIntegrator> integrator_;
  std::vector<double> built_from_;  // parameter values the integrator was built with
  plant::RobotKinematics kinematics_;
  std::string failure_;
  Internal internal_{};
};

}  // namespace dualcap::fmus
