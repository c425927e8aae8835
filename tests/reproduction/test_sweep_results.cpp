// sweep.csv read back for the comparison: every run of a real sweep, the case points found,
// and files that are not a finished sweep refused with the file and the reason.
#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <string>

#include "dualcap/reproduction/sweep_results.hpp"
#include "dualcap/sweep/row_check.hpp"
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
    } catch (const std::exception& e) {  // runtime_error for the header, sweep::RowError for a row
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("sweep.csv"), std::string::npos) << e.what();
    }
  };
  const std::string header =
      "run_id,controller.control.tracking_angle,controller.control.speed_ratio,V_h,outcome,reason_kind,arm,reason,capture_time,"
      "decided_time,end_time,impacts1,impacts2,final_target_omega,final_base_omega,max_normal_force,status,error,"
      "wall_time\n";
  expect_refusal("run_id,contact.contact.friction,outcome\n0,0.1,capture\n", "no column controller.control.tracking_angle");
  expect_refusal(header + "0,65,7,0.25,captured,grasp_held,0,\"x\",0.1,0.1,0.1,1,1,3,0,1,ok,\"\",0.1\n",
                 "outcome: \"captured\" is not capture, base_collision or escape");
  expect_refusal(header + "0,65,seven,0.25,capture,grasp_held,0,\"x\",0.1,0.1,0.1,1,1,3,0,1,ok,\"\",0.1\n",
                 "controller.control.speed_ratio");
  expect_refusal(header + "0,65,7,0.25,capture,grasp_held,0,\"x\",0.1,0.1,0.1,one,1,3,0,1,ok,\"\",0.1\n", "impacts1");
  expect_refusal(header + "0,65,7,0.25,capture,held,0,\"x\",0.1,0.1,0.1,1,1,3,0,1,ok,\"\",0.1\n",
                 "reason_kind: \"held\" is not a reason for capture");
  EXPECT_THROW((void)read_sweep_results(dir / "missing.csv"), std::runtime_error);
  // A failed run is read as failed, without its empty result fields.
  support::write_text(dir / "sweep.csv", header + "0,65,7,0.25,,,,\"\",,,,,,,,,failed,\"boom\",0.1\n");
  const SweepResults failed = read_sweep_results(dir / "sweep.csv");
  ASSERT_EQ(failed.runs.size(), 1u);
  EXPECT_TRUE(failed.runs[0].failed);
}

namespace {

// The small sweep, made once; each test spoils a copy of its table.
class BadRowsReport : public ::testing::TestWithParam<support::BadRow> {
 protected:
  static void SetUpTestSuite() {
    pristine_ = std::make_unique<ScratchDir>("report-rows-pristine");
    (void)sweep::run_sweep(support::small_sweep(*pristine_ / "sweep", 2));
  }
  static void TearDownTestSuite() { pristine_.reset(); }
  void SetUp() override { std::filesystem::copy(pristine_->path(), dir_.path(), std::filesystem::copy_options::recursive); }

  static inline std::unique_ptr<ScratchDir> pristine_;
  ScratchDir dir_{"report-rows"};
  const sweep::GridDesign design_{sweep::parse_grid(support::kSmallGrid, "grid")};
};

}  // namespace

// The report's reader refuses each bad row with the file, line, run and field, in one line.
TEST_P(BadRowsReport, TheReaderRefusesTheTable) {
  const auto table = dir_ / "sweep" / "sweep.csv";
  ASSERT_NO_THROW((void)read_sweep_results(table, design_));
  support::write_text(table, GetParam().edit(support::read_text(table)));
  const auto before = support::snapshot(dir_.path());
  try {
    (void)read_sweep_results(table, design_);
    ADD_FAILURE() << "accepted";
  } catch (const sweep::RowError& e) {
    const std::string text = e.what();
    EXPECT_EQ(text.rfind(table.string() + ":", 0), 0u) << text;
    EXPECT_NE(text.find(GetParam().message), std::string::npos) << text;
    EXPECT_EQ(text.find('\n'), std::string::npos) << text;
  }
  EXPECT_EQ(support::snapshot(dir_.path()), before);
}

INSTANTIATE_TEST_SUITE_P(EachClass, BadRowsReport, ::testing::ValuesIn(support::bad_rows()),
                         [](const ::testing::TestParamInfo<support::BadRow>& info) { return info.param.name; });

// A sweep with fewer rows than its design is not reported as the sweep.
TEST_F(BadRowsReport, AnIncompleteSweepIsRefused) {
  const auto table = dir_ / "sweep" / "sweep.csv";
  auto lines = support::lines_of(support::read_text(table));
  lines.resize(1 + 3);  // the header and 3 of the 8 runs
  std::string text;
  for (const std::string& line : lines) text += line + "\n";
  support::write_text(table, text);
  try {
    (void)read_sweep_results(table, design_);
    ADD_FAILURE() << "accepted";
  } catch (const IncompleteSweepError& e) {
    EXPECT_EQ(e.rows(), 3u);
    EXPECT_EQ(e.runs(), 8u);
    EXPECT_EQ(std::string(e.what()), table.string() + " holds 3 of the 8 runs of its sweep: finish the sweep before reporting on it");
  }
  // Without the design only the rows are checked.
  EXPECT_EQ(read_sweep_results(table).runs.size(), 3u);
}
