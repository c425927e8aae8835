// The per-point path of both engines, with the trajectory writer observing, allocates nothing:
// a run twice as long makes exactly as many allocations (setup only). Global allocations are
// counted by replacing operator new in this test binary (the FMUs' own allocator, linked
// inside their shared objects, is not counted: the FMU tests check their side).
#include <gtest/gtest.h>

#include "counting_operator_new.hpp"

#include <atomic>
#include <cstdlib>
#include <new>

#include "dualcap/sweep/direct_engine.hpp"
#include "dualcap/sweep/fmu_engine.hpp"
#include "dualcap/sweep/trajectory_csv.hpp"
#include "support.hpp"

namespace {
std::atomic<long>& allocation_count = dualcap::testing::operator_new_calls;
}  // namespace

namespace dualcap::sweep {
namespace {

// Allocations of one run to `end_time`; V_h = 0.05 m/s: no contact before 0.9 s, so the run
// is undecided until its end and the outcome's words are formatted once, at the end.
long allocations(RunEngine& engine, double end_time, const std::filesystem::path& csv) {
  RunSpec spec = RunSpec::paper_case(*scenario::paper_case(2));
  spec.options.rules.end_time = end_time;
  TrajectoryCsv writer(csv, 0.0);
  const long before = allocation_count.load();
  const auto summary = engine.run(spec, &writer);
  const long used = allocation_count.load() - before;
  writer.finish();
  EXPECT_EQ(summary.verdict.outcome, scenario::Outcome::escape);
  EXPECT_EQ(summary.steps, std::lround(end_time / 1e-3) + 1);
  return used;
}

TEST(Allocation, TheDirectEnginesPerPointPathAllocatesNothing) {
  support::ScratchDir dir("alloc");
  DirectEngine engine;
  (void)allocations(engine, 0.1, dir / "warm.csv");  // first-use allocations out of the way
  const long shorter = allocations(engine, 0.3, dir / "short.csv");
  EXPECT_GT(shorter, 0);  // the counter sees the setup: it would see per-point allocations too
  EXPECT_EQ(allocations(engine, 0.6, dir / "long.csv"), shorter);
}

TEST(Allocation, TheFmuEnginesPerPointPathAllocatesNothing) {
  support::ScratchDir dir("alloc");
  FmuEngine engine(default_capture_system());
  (void)allocations(engine, 0.1, dir / "warm.csv");
  const long shorter = allocations(engine, 0.3, dir / "short.csv");
  EXPECT_GT(shorter, 0);  // the counter sees the setup: it would see per-point allocations too
  EXPECT_EQ(allocations(engine, 0.6, dir / "long.csv"), shorter);
}

}  // namespace
}  // namespace dualcap::sweep
