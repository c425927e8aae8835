// sweep.csv read back for the comparison: every run of a real sweep, the case points found,
// and files that are not a finished sweep refused with the file and the reason.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "dualcap/reproduction/sweep_results.hpp"
#include "support.hpp"

using namespace dualcap;
using namespace dualcap::reproduction;
using dualcap::sweep::support::ScratchDir;
namespace support = dualcap::sweep::support;

TEST(SweepResults, ReadsEveryRunOfASweep) {
  ScratchDir dir("reproduction-read");
  const auto report = sweep::run_sweep(support::small_sweep(dir / "sweep", 2));
  const SweepResults results = read_sweep_results(report.table);
  ASSERT_EQ(results.runs.size(), 8u);
  int captures = 0, escapes = 0;
  for (const RunResult& r : results.runs) {
    EXPECT_FALSE(r.failed);
    captures += r.outcome == scenario::Outcome::capture;
    escapes += r.outcome == scenario::Outcome::escape;
  }
  // The small grid's end time (0.3 s) lets V_h = 0.25 capture (0.18 s) and V_h = 0.1 time out.
  EXPECT_EQ(captures, 4);
  EXPECT_EQ(escapes, 4);
  const auto at = results.at(65.0, 7.0, 0.25);
  ASSERT_TRUE(at.has_value());
  EXPECT_EQ(at->outcome, scenario::Outcome::capture);
  EXPECT_NEAR(at->decided_time, 0.183, 1e-9);
  EXPECT_EQ(at->impacts, (std::array<int, 2>{1, 1}));
  EXPECT_FALSE(results.at(65.0, 7.0, 0.3).has_value());
}

TEST(SweepResults, RefusesWhatIsNotASweepTable) {
  ScratchDir dir("reproduction-bad");
  const auto expect_refusal = [&](const std::string& text, const std::string& message) {
    support::write_text(dir / "sweep.csv", text);
    try {
      (void)read_sweep_results(dir / "sweep.csv");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("sweep.csv"), std::string::npos) << e.what();
    }
  };
  const std::string header =
      "run_id,controller.control.tracking_angle,controller.control.speed_ratio,V_h,outcome,reason_kind,arm,reason,capture_time,"
      "decided_time,end_time,impacts1,impacts2,final_target_omega,final_base_omega,max_normal_force,status,error,"
      "wall_time\n";
  expect_refusal("run_id,contact.contact.friction,outcome\n0,0.1,capture\n", "no column controller.control.tracking_angle");
  expect_refusal(header + "0,65,7,0.25,captured,grasp_held,0,\"x\",0.1,0.1,0.1,1,1,3,0,1,ok,\"\",0.1\n", "unknown outcome");
  expect_refusal(header + "0,65,seven,0.25,capture,grasp_held,0,\"x\",0.1,0.1,0.1,1,1,3,0,1,ok,\"\",0.1\n",
                 "controller.control.speed_ratio");
  expect_refusal(header + "0,65,7,0.25,capture,grasp_held,0,\"x\",0.1,0.1,0.1,one,1,3,0,1,ok,\"\",0.1\n", "impacts1");
  expect_refusal(header + "0,65,7,0.25,capture,held,0,\"x\",0.1,0.1,0.1,1,1,3,0,1,ok,\"\",0.1\n", "unknown reason_kind");
  EXPECT_THROW((void)read_sweep_results(dir / "missing.csv"), std::runtime_error);
  // A failed run is read as failed, without its empty result fields.
  support::write_text(dir / "sweep.csv", header + "0,65,7,0.25,,,,\"\",,,,,,,,,failed,\"boom\",0.1\n");
  const SweepResults failed = read_sweep_results(dir / "sweep.csv");
  ASSERT_EQ(failed.runs.size(), 1u);
  EXPECT_TRUE(failed.runs[0].failed);
}
