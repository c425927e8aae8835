// The in-process engine as a master::Simulation, stepped by the master's one loop (master::run)
// like the capture system: DirectSimulation's signals under the system's names
// (capture_channels.hpp) and with the co-simulation's timing, so that one observer judges both
// engines. After a step t_n -> t_{n+1} the plant's channels hold its state at t_{n+1}, the
// contact's and the controller's what they computed at t_n: an FMU reports its outputs after
// stepping from t_n. While a hand is in contact by the flags last reported, a step is cut into
// sub-steps of Setup::contact_step (master::SubSteps), as the system's StepRefinement does on
// the same flags.
#pragma once

#include <array>
#include <span>
#include <vector>

#include "dualcap/direct/capture_channels.hpp"
#include "dualcap/direct/direct_simulation.hpp"
#include "dualcap/master/algorithm/simulation.hpp"

namespace dualcap::direct {

class InProcessSimulation final : public master::Simulation {
 public:
  explicit InProcessSimulation(const Setup& scenario, ContactCoupling coupling = ContactCoupling::sampled);

  [[nodiscard]] std::span<const master::Channel> channels() const override { return channels_; }
  [[nodiscard]] bool can_handle_variable_step() const override { return true; }
  // The scenario starts at t = 0: another start is refused (std::invalid_argument).
  void initialize(double start, double stop) override;
  // Throws std::runtime_error with the integrator's message when the plant fails.
  void step(double time, double step_size) override;
  [[nodiscard]] master::Sample sample() override;
  void terminate() override {}

 private:
  void hold_unit_signals();  // the contact's and controller's signals of the current point
  void advance(double to);
  [[nodiscard]] bool held_contact() const noexcept;

  DirectSimulation sim_;
  double contact_step_;
  std::vector<master::Channel> channels_;
  std::array<double, kCaptureChannelCount> numbers_{};
};

}  // namespace dualcap::direct
