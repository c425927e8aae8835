#include "dualcap/scenario/coupling_accuracy.hpp"

#include <cmath>
#include <stdexcept>

#include "dualcap/scenario/direct_run.hpp"

namespace dualcap::scenario {

namespace {

CouplingMetrics measure(const direct::Setup& scenario, direct::ContactCoupling coupling,
                        double end_time) {
  RunOptions options;
  options.rules.end_time = end_time;
  options.stop_when_decided = false;
  options.coupling = coupling;
  CouplingMetrics m;
  bool touched = false, after_first = false;
  run_direct(scenario, options, [&](const CapturePoint& p) {
    const bool a = p.signals.outcome.in_contact[0], b = p.signals.outcome.in_contact[1];
    if (a && b && !m.capture_time) m.capture_time = p.signals.outcome.time;
    if (a || b) touched = true;
    if (touched && !a && !b && !after_first) {
      after_first = true;
      m.target_velocity = p.state.target().velocity;
      m.target_spin = p.state.target().angular_velocity;
    }
  });
  if (!after_first) {
    throw std::runtime_error("coupling study: the first impact is not over by t = " +
                             std::to_string(end_time) + " s");
  }
  return m;
}

MetricErrors compare(const CouplingMetrics& ref, const CouplingMetrics& m) {
  MetricErrors e;
  e.velocity = (m.target_velocity - ref.target_velocity).norm();
  e.spin = std::abs(m.target_spin - ref.target_spin);
  if (m.capture_time && ref.capture_time) e.capture_time = std::abs(*m.capture_time - *ref.capture_time);
  return e;
}

direct::Setup reference_of(direct::Setup s, double controller_step, double tolerance) {
  s.communication_step = controller_step;
  s.contact_step = 0.0;
  s.integrator = reference_integrator(s.integrator, tolerance);
  return s;
}

}  // namespace

plant::IntegratorSettings reference_integrator(plant::IntegratorSettings settings, double tolerance) {
  settings.relative_tolerance = tolerance;
  settings.absolute_tolerance = tolerance * 1e-2;
  if (settings.method == plant::IntegratorMethod::arkode_erk) settings.order = 4;
  return settings;
}

CouplingStudy measure_coupling_error(const direct::Setup& scenario,
                                     const CouplingStudySettings& settings) {
  CouplingStudy study;
  study.reference_step = settings.reference_step;
  study.reference = measure(reference_of(scenario, settings.reference_step, settings.reference_tolerance),
                            direct::ContactCoupling::continuous, settings.end_time);

  auto run = [&](double step, double contact_step) {
    direct::Setup s = scenario;
    s.communication_step = step;
    s.contact_step = contact_step;
    CouplingRun r{step, contact_step, measure(s, direct::ContactCoupling::sampled, settings.end_time), {}, {}};
    const CouplingMetrics same_control =
        measure(reference_of(scenario, step, settings.reference_tolerance),
                direct::ContactCoupling::continuous, settings.end_time);
    r.coupling = compare(same_control, r.metrics);
    r.total = compare(study.reference, r.metrics);
    study.runs.push_back(r);
  };
  for (double h : settings.steps) run(h, 0.0);
  for (double h : settings.contact_refined) run(h, settings.contact_step);
  return study;
}

double observed_order(double coarse_error, double fine_error, double step_ratio) {
  return std::log(coarse_error / fine_error) / std::log(step_ratio);
}

}  // namespace dualcap::scenario
