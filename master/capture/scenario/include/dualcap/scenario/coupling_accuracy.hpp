// The co-simulation's coupling error, measured against the monolithic reference (contact inside
// the ODE, tight tolerance, fine controller sampling) on one case.
#pragma once

#include <optional>
#include <vector>

#include "dualcap/direct/setup.hpp"

namespace dualcap::scenario {

// What is compared: the target's motion once the first impact is over, and the capture time.
struct CouplingMetrics {
  Vec2 target_velocity = Vec2::Zero();  // m/s, at the first point with no contact after one
  double target_spin = 0.0;             // rad/s, same point
  std::optional<double> capture_time;   // s, first point with both hands in contact
};

struct MetricErrors {
  double velocity = 0.0;  // |v - v_ref|, m/s
  double spin = 0.0;      // |w - w_ref|, rad/s
  std::optional<double> capture_time;  // |t - t_ref|, s
};

struct CouplingRun {
  double step = 0.0;          // communication step, s
  double contact_step = 0.0;  // finer step while in contact (0: none), s
  CouplingMetrics metrics;
  // Against the reference with the controller sampled at the same step: the error of the
  // sample-and-hold contact coupling alone.
  MetricErrors coupling;
  // Against the fine reference: coupling plus the controller's own sample period.
  MetricErrors total;
};

struct CouplingStudy {
  CouplingMetrics reference;
  double reference_step = 0.0;
  std::vector<CouplingRun> runs;
};

struct CouplingStudySettings {
  std::vector<double> steps{2e-3, 1e-3, 5e-4, 2.5e-4};
  std::vector<double> contact_refined{1e-3};  // runs at this step with contact_step below
  double contact_step = 1e-4;
  double reference_step = 2.5e-5;   // controller sample period of the reference, s
  double reference_tolerance = 1e-11;
  double end_time = 1.0;            // s; enough for the first impact and its aftermath
};

// The monolithic reference's integrator (the accuracy study's and `dualcap bench`'s (c)): the
// given settings at `tolerance` (absolute 1e-2 of it), ERK with the order-4 table. At 1e-11 the
// default order-3 table (docs/INTEGRATOR.md) takes twice the steps for the same reference.
plant::IntegratorSettings reference_integrator(plant::IntegratorSettings settings, double tolerance);

// Throws std::runtime_error when a run fails or never completes a first impact.
CouplingStudy measure_coupling_error(const direct::Setup& scenario,
                                     const CouplingStudySettings& settings);

// log2(e_coarse / e_fine) for steps halving: the observed order of convergence.
double observed_order(double coarse_error, double fine_error, double step_ratio);

}  // namespace dualcap::scenario
