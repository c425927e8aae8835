// The FMU engine (three FMUs through the master's system) against the in-process engine: the same
// points, outcomes and trajectories bit for bit (also from an off-centre target, and with steps
// refined in contact); what the FMUs cannot do is refused rather than silently ignored.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "dualcap/sweep/direct_engine.hpp"
#include "dualcap/sweep/fmu_engine.hpp"
#include "support.hpp"

using namespace dualcap;
using namespace dualcap::sweep;

namespace {

class Record final : public RunObserver {
 public:
  void on_point(const TrajectoryRow& r) override {
    rows.push_back(r);
  }
  std::vector<TrajectoryRow> rows;
};

// Runs `spec` on both engines and compares the summaries and every recorded point (states, normal
// forces, a tip position) bit for bit: the same loop steps the same libraries with the same inputs
// in the same order, whether through the FMUs or in-process.
scenario::RunSummary expect_engines_agree(const RunSpec& spec) {
  Record fmu_points, direct_points;
  FmuEngine fmu(default_capture_system());
  DirectEngine direct;
  const auto a = fmu.run(spec, &fmu_points);
  const auto b = direct.run(spec, &direct_points);
  EXPECT_EQ(a.verdict.outcome, b.verdict.outcome);
  EXPECT_EQ(a.verdict.reason, b.verdict.reason);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.impacts, b.impacts);
  EXPECT_EQ(a.final_target_spin, b.final_target_spin);
  EXPECT_EQ(a.final_base_spin, b.final_base_spin);
  EXPECT_EQ(a.max_normal_force, b.max_normal_force);
  EXPECT_EQ(fmu_points.rows.size(), direct_points.rows.size());
  std::size_t differing = 0;
  for (std::size_t i = 0; i < std::min(fmu_points.rows.size(), direct_points.rows.size()); ++i) {
    const auto& x = fmu_points.rows[i];
    const auto& y = direct_points.rows[i];
    EXPECT_EQ(x.time, y.time);
    EXPECT_EQ(x.in_contact, y.in_contact) << "t = " << x.time;
    EXPECT_EQ(x.phase, y.phase) << "t = " << x.time;
    differing += x.q != y.q || x.qdot != y.qdot || x.normal_force != y.normal_force ||
                 x.joints[0][3] != y.joints[0][3];
  }
  EXPECT_EQ(differing, 0u) << "points whose state, forces or tip differ";
  return a;
}

}  // namespace

TEST(FmuEngine, AgreesWithTheInProcessEngineThroughTheImpacts) {
  RunSpec spec = RunSpec::paper_case(*scenario::paper_case(3));
  spec.options.stop_when_decided = false;
  spec.options.rules.end_time = 1.0;  // the first impacts and their aftermath
  const auto a = expect_engines_agree(spec);
  // The run went through contact: the comparison covers the impacts.
  EXPECT_GE(a.impacts[0] + a.impacts[1], 2);
}

// The plant FMU's init.target.dx is the direct path's initial.target_offset: an off-centre start, whose
// first contact is one-sided, agrees through the repeated, alternating impacts it gives.
TEST(FmuEngine, AgreesOnAnOffCentreStartThroughRepeatedImpacts) {
  RunSpec spec = RunSpec::paper_case(*scenario::paper_case(3));
  support::set(spec, "plant.init.target.dx", 0.01);
  spec.options.rules.end_time = 4.0;
  const auto a = expect_engines_agree(spec);
  EXPECT_GE(a.impacts[0], 2);
  EXPECT_GE(a.impacts[1], 2);
}

TEST(FmuEngine, ASweepGivesTheInProcessOutcomes) {
  support::ScratchDir dir("fmu-sweep");
  SweepSettings fmu = support::small_sweep(dir / "fmu", 2);
  fmu.engine = engine_factory(EngineKind::fmu);
  fmu.engine_name = "fmu";
  const auto a = support::lines_of(support::read_text(run_sweep(fmu).table));
  const auto b = support::lines_of(support::read_text(run_sweep(support::small_sweep(dir / "direct", 2)).table));
  ASSERT_EQ(a.size(), b.size());
  const auto header = support::csv_fields(a[0]);
  for (std::size_t i = 1; i < a.size(); ++i) {
    const auto x = support::csv_fields(a[i]), y = support::csv_fields(b[i]);
    ASSERT_EQ(x.size(), header.size());
    for (std::size_t c = 0; c < header.size(); ++c) {
      if (header[c] == "wall_time") continue;
      EXPECT_EQ(x[c], y[c]) << header[c] << " of run " << x[0];  // every figure, to the last digit
    }
  }
}

// run.contact_step: the system's StepRefinement on the contact flags and the in-process engine's
// sub-steps are one refinement (master::SubSteps, on the flags last reported).
TEST(FmuEngine, AgreesWithTheInProcessEngineWhenStepsAreRefinedInContact) {
  RunSpec spec = RunSpec::paper_case(*scenario::paper_case(3));
  spec.options.stop_when_decided = false;
  spec.options.rules.end_time = 0.4;  // the first impacts
  spec.contact_step = 1e-4;
  const auto refined = expect_engines_agree(spec);
  EXPECT_GE(refined.impacts[0] + refined.impacts[1], 2);
  spec.contact_step = 0.0;
  Record coarse;
  (void)DirectEngine().run(spec, &coarse);
  EXPECT_NE(coarse.rows.back().qdot[11], refined.final_target_spin);  // target omega  // the refinement acted
}

TEST(FmuEngine, RefusesWhatTheFmusDoNotOffer) {
  FmuEngine fmu(default_capture_system());
  RunSpec continuous;
  continuous.options.coupling = direct::ContactCoupling::continuous;
  EXPECT_THROW((void)fmu.run(continuous), std::invalid_argument);
  RunSpec invalid;
  support::set(invalid, "contact.contact.stiffness", -1.0);
  EXPECT_THROW((void)fmu.run(invalid), std::invalid_argument);
  EXPECT_THROW((void)engine_factory(EngineKind::fmu, {"/nonexistent/capture.ssp"}), std::invalid_argument);
}
