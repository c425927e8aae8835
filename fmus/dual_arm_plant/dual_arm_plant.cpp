#include "dual_arm_plant.hpp"

#include "dualcap/plant/parameter_fields.hpp"
#include "dualcap/plant/robot_model.hpp"
#include "dualcap/plant/state.hpp"

namespace dualcap::fmus {

namespace {

constexpr const char* kAxis[] = {"x", "y"};

}  // namespace

DualArmPlant::DualArmPlant()
    : FieldUnit({.model_name = "DualArmPlant",
                 .model_identifier = "DualArmPlant",
                 .description = "Planar free-floating dual-arm space robot and a free cylindrical "
                                "target (Eq. 1), integrated by SUNDIALS over each communication step",
                 .default_experiment = {.start_time = 0.0, .stop_time = 30.0, .tolerance = 1e-8,
                                        .step_size = 1e-3}}) {
  const plant::PlantParameters table1 = plant::PlantParameters::paper();
  robot_ = declare(plant::robot_parameter_fields(), table1);
  target_inertia_ = declare(plant::target_inertia_fields(), table1);
  initial_ = declare(plant::initial_condition_fields(), plant::default_initial_conditions());
  solver_ = declare(plant::integrator_fields(), plant::IntegratorSettings{});

  for (int k = 0; k < plant::kArms; ++k) {
    const std::string arm = "arm" + std::to_string(k + 1);
    for (int j = 0; j < plant::kLinksPerArm; ++j) {
      input(fmu::indexed(arm + ".tau", j + 1), inputs_.joint_torque(3 * k + j), 0.0, "N.m",
            "Torque of joint " + std::to_string(j + 1) + " of arm " + std::to_string(k + 1));
    }
  }
  for (int k = 0; k < plant::kArms; ++k) {
    const std::string tip = "tip" + std::to_string(k + 1);
    Wrench2& w = inputs_.tip_wrench[k];
    for (int a = 0; a < 2; ++a) {
      input(tip + ".f" + kAxis[a], w.force(a), 0.0, "N",
            std::string("Contact force on hand tip ") + std::to_string(k + 1) + " along " + kAxis[a]);
    }
    input(tip + ".mz", w.moment, 0.0, "N.m",
          "Contact moment on hand tip " + std::to_string(k + 1) + " about the tip-sphere centre");
  }
  for (int a = 0; a < 2; ++a) {
    input(std::string("target.f") + kAxis[a], inputs_.target_wrench.force(a), 0.0, "N",
          std::string("Contact force on the target along ") + kAxis[a]);
  }
  input("target.mz", inputs_.target_wrench.moment, 0.0, "N.m",
        "Contact moment on the target about its centre of mass");

  declare_body("base", out_.base, "the base centre of mass");
  for (int k = 0; k < plant::kArms; ++k) {
    const std::string arm = "arm" + std::to_string(k + 1);
    for (int j = 0; j < plant::kLinksPerArm; ++j) {
      output(fmu::indexed(arm + ".q", j + 1), out_.q[k][j], "rad",
             "Angle of joint " + std::to_string(j + 1) + " of arm " + std::to_string(k + 1) +
                 ", relative to the previous link");
    }
    for (int j = 0; j < plant::kLinksPerArm; ++j) {
      output(fmu::indexed(arm + ".qd", j + 1), out_.qd[k][j], "rad/s",
             "Rate of joint " + std::to_string(j + 1) + " of arm " + std::to_string(k + 1));
    }
  }
  for (int k = 0; k < plant::kArms; ++k) {
    declare_body("tip" + std::to_string(k + 1), out_.tip[k],
                 "hand-tip sphere centre " + std::to_string(k + 1) + " (angle: link 3)");
  }
  declare_body("target", out_.target, "the target centre of mass");
  output("robot.px", out_.robot_px, "kg.m/s", "Linear momentum of the robot along x");
  output("robot.py", out_.robot_py, "kg.m/s", "Linear momentum of the robot along y");
  output("robot.L", out_.robot_l, "kg.m2/s", "Angular momentum of the robot about the inertial origin");
  output("target.px", out_.target_px, "kg.m/s", "Linear momentum of the target along x");
  output("target.py", out_.target_py, "kg.m/s", "Linear momentum of the target along y");
  output("target.L", out_.target_l, "kg.m2/s", "Angular momentum of the target about the inertial origin");
  output("robot.energy", out_.robot_energy, "J", "Kinetic energy of the robot");
  output("target.energy", out_.target_energy, "J", "Kinetic energy of the target");

  bind_internal_state(internal_);
}

void DualArmPlant::declare_body(const std::string& prefix, BodyOutputs& b, const std::string& what) {
  output(prefix + ".x", b.x, "m", "Position x of " + what);
  output(prefix + ".y", b.y, "m", "Position y of " + what);
  output(prefix + ".theta", b.theta, "rad", "Angle of " + what);
  output(prefix + ".vx", b.vx, "m/s", "Velocity x of " + what);
  output(prefix + ".vy", b.vy, "m/s", "Velocity y of " + what);
  output(prefix + ".omega", b.omega, "rad/s", "Angular velocity of " + what);
}

std::vector<double> DualArmPlant::parameter_values() const {
  std::vector<double> v;
  for (const auto& var : variables()) {
    if (!var.is_parameter()) continue;
    v.push_back(var.real ? *var.real : var.integer ? *var.integer : var.boolean ? *var.boolean : 0.0);
  }
  return v;
}

void DualArmPlant::read_parameters() {
  params_ = plant::PlantParameters::paper();
  read(robot_, params_);
  read(target_inertia_, params_);
  init_ = plant::default_initial_conditions();
  read(initial_, init_);
  settings_ = {};
  read(solver_, settings_);
  if (experiment_.tolerance_defined) settings_.relative_tolerance = experiment_.tolerance;
}

plant::PlantState DualArmPlant::initial_state() const { return plant::initial_state(params_, init_); }

void DualArmPlant::publish(const plant::RobotModel& model, const plant::PlantState& s,
                           const plant::RobotKinematics& kin) {
  using namespace plant::index;
  const plant::RobotVector qdot = s.robot_qdot();
  auto body = [](BodyOutputs& b, const BodyState2& st) {
    b = {st.position.x(), st.position.y(), st.angle, st.velocity.x(), st.velocity.y(), st.angular_velocity};
  };
  body(out_.base, {{s.q[base_x], s.q[base_y]}, s.q[base_theta], {s.qdot[base_x], s.qdot[base_y]}, s.qdot[base_theta]});
  for (int k = 0; k < plant::kArms; ++k) {
    for (int j = 0; j < plant::kLinksPerArm; ++j) {
      out_.q[k][j] = s.q[arm(k) + j];
      out_.qd[k][j] = s.qdot[arm(k) + j];
    }
    body(out_.tip[k], kin.tips[k].pose_twist);
  }
  const BodyState2 target = s.target();
  body(out_.target, target);
  // The base rows of H qdot (Eq. 1) are the robot's linear momentum and its angular momentum
  // about the base centre of mass: the same as RobotModel::momentum without a second pass over
  // the chain on every step. About the origin: L = L_b + p_b x P.
  const Eigen::Vector3d base_rows = kin.mass_matrix.topRows<3>() * qdot;
  const Vec2 linear = base_rows.head<2>();
  const plant::Momentum tgt = plant::target_momentum(params_.target, target);
  out_.robot_px = linear.x();
  out_.robot_py = linear.y();
  out_.robot_l = base_rows[2] + cross(Vec2{s.q[base_x], s.q[base_y]}, linear);
  out_.target_px = tgt.linear.x();
  out_.target_py = tgt.linear.y();
  out_.target_l = tgt.angular;
  out_.robot_energy = model.kinetic_energy(kin, qdot);
  out_.target_energy = plant::target_kinetic_energy(params_.target, target);
}

void DualArmPlant::update_initial_outputs() {
  read_parameters();
  const plant::RobotModel model(params_);  // validates the parameters
  const plant::PlantState state = initial_state();
  model.evaluate(state.robot_q(), state.robot_qdot(), kinematics_);
  publish(model, state, kinematics_);
}

void DualArmPlant::build_integrator() {
  read_parameters();
  settings_.validate();
  integrator_.emplace(params_, settings_);
  built_from_ = parameter_values();
}

void DualArmPlant::exit_initialization() {
  build_integrator();
  const plant::PlantState state = initial_state();  // validates the parameters
  integrator_->reset(experiment_.start_time, state);
  integrator_->set_inputs(inputs_);
  publish(integrator_->model(), integrator_->state(), integrator_->kinematics());
}

fmu::StepOutcome DualArmPlant::do_step(double time, double step) {
  integrator_->set_inputs(inputs_);  // held over the step (canInterpolateInputs = false)
  const plant::AdvanceResult r = integrator_->advance(time + step);  // Eq. (1), robot + target
  publish(integrator_->model(), integrator_->state(), integrator_->kinematics());
  if (r.ok) return fmu::StepOutcome::complete(time + step);
  failure_ = r.message;  // failure path only
  return fmu::StepOutcome::partial(r.reached_time, failure_);
}

void DualArmPlant::reset() {
  integrator_.reset();
  experiment_ = {};
  internal_ = {};
}

void DualArmPlant::capture_internal_state() {
  internal_ = {};
  if (!integrator_) return;
  const plant::IntegratorSnapshot snap = integrator_->snapshot();
  internal_.built = 1;
  internal_.time = snap.time;
  for (int i = 0; i < plant::kPlantDof; ++i) {
    internal_.q[i] = snap.state.q[i];
    internal_.qdot[i] = snap.state.qdot[i];
  }
  for (int i = 0; i < plant::kArmDof; ++i) internal_.joint_torque[i] = snap.inputs.joint_torque[i];
  for (int k = 0; k < plant::kArms; ++k) {
    internal_.tip_wrench[3 * k] = snap.inputs.tip_wrench[k].force.x();
    internal_.tip_wrench[3 * k + 1] = snap.inputs.tip_wrench[k].force.y();
    internal_.tip_wrench[3 * k + 2] = snap.inputs.tip_wrench[k].moment;
  }
  internal_.target_wrench = {snap.inputs.target_wrench.force.x(), snap.inputs.target_wrench.force.y(),
                             snap.inputs.target_wrench.moment};
  internal_.next_step_hint = snap.next_step_hint;
}

void DualArmPlant::restore_internal_state() {
  if (internal_.built == 0) {
    integrator_.reset();  // a state from before initialization
    return;
  }
  // The variables (parameters included) were restored first: rebuild only if they differ.
  if (!integrator_ || parameter_values() != built_from_) build_integrator();
  plant::IntegratorSnapshot snap;
  snap.time = internal_.time;
  for (int i = 0; i < plant::kPlantDof; ++i) {
    snap.state.q[i] = internal_.q[i];
    snap.state.qdot[i] = internal_.qdot[i];
  }
  for (int i = 0; i < plant::kArmDof; ++i) snap.inputs.joint_torque[i] = internal_.joint_torque[i];
  for (int k = 0; k < plant::kArms; ++k) {
    snap.inputs.tip_wrench[k].force = {internal_.tip_wrench[3 * k], internal_.tip_wrench[3 * k + 1]};
    snap.inputs.tip_wrench[k].moment = internal_.tip_wrench[3 * k + 2];
  }
  snap.inputs.target_wrench.force = {internal_.target_wrench[0], internal_.target_wrench[1]};
  snap.inputs.target_wrench.moment = internal_.target_wrench[2];
  snap.next_step_hint = internal_.next_step_hint;
  integrator_->restore(snap);  // re-initialises the solver (docs/MODEL.md §6)
}

}  // namespace dualcap::fmus
