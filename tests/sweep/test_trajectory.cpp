// The direct engine's observer rows and trajectory.csv: the drawing points agree with forward
// kinematics written out here from the geometry of docs/MODEL.md §2, the rows follow the output
// interval, and the per-point signals add up to the run's summary.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "dualcap/sweep/direct_engine.hpp"
#include "dualcap/sweep/trajectory_csv.hpp"
#include "support.hpp"

using namespace dualcap;
using namespace dualcap::sweep;
using support::ScratchDir;

namespace {

std::map<std::string, std::vector<double>> read_columns(const std::filesystem::path& file) {
  const auto lines = support::lines_of(support::read_text(file));
  std::vector<std::string> names;
  std::string cell;
  std::istringstream header(lines.at(0));
  while (std::getline(header, cell, ',')) names.push_back(cell.substr(1, cell.size() - 2));  // quoted
  std::map<std::string, std::vector<double>> columns;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    std::istringstream row(lines[i]);
    for (std::size_t c = 0; std::getline(row, cell, ','); ++c) columns[names.at(c)].push_back(std::stod(cell));
  }
  return columns;
}

class Collect final : public RunObserver {
 public:
  void on_point(const TrajectoryRow& row) override {
    max_force = std::max({max_force, row.normal_force[0], row.normal_force[1]});
    ++points;
  }
  double max_force = 0.0;
  long points = 0;
};

}  // namespace

TEST(Trajectory, DrawingPointsAreTheForwardKinematicsOfTheStatesColumns) {
  ScratchDir dir("trajectory");
  RunSpec spec = RunSpec::paper_case(*scenario::paper_case(3));
  spec.options.stop_when_decided = false;
  spec.options.rules.end_time = 1.0;  // through the first impacts
  TrajectoryCsv csv(dir / "t.csv", 0.01);
  DirectEngine engine;
  const auto summary = engine.run(spec, &csv);
  csv.commit();
  auto c = read_columns(dir / "t.csv");
  ASSERT_EQ(c["time"].size(), 101u);  // 0, 0.01, ..., 1.0
  EXPECT_EQ(c["time"].back(), summary.end_time);
  EXPECT_NEAR(c["time"][37], 0.37, 1e-12);

  const auto p = support::scenario_of(spec).plant;
  for (std::size_t i = 0; i < c["time"].size(); i += 10) {
    const double xb = c["base.x"][i], yb = c["base.y"][i], tb = c["base.theta"][i];
    const double ct = std::cos(tb), st = std::sin(tb);
    for (int k = 0; k < 2; ++k) {
      const std::string arm = "arm" + std::to_string(k + 1);
      // Shoulder: base centre + R(theta_b) * shoulder; link j points at 90 deg + theta_b + sum phi.
      double x = xb + ct * p.arms[k].shoulder.x() - st * p.arms[k].shoulder.y();
      double y = yb + st * p.arms[k].shoulder.x() + ct * p.arms[k].shoulder.y();
      EXPECT_NEAR(c[arm + ".shoulder.x"][i], x, 1e-12);
      EXPECT_NEAR(c[arm + ".shoulder.y"][i], y, 1e-12);
      double angle = M_PI / 2 + tb;
      const char* names[] = {".elbow", ".wrist", ".tip"};
      for (int j = 0; j < 3; ++j) {
        angle += c[arm + ".q" + std::to_string(j + 1)][i];
        x += p.arms[k].links[j].length * std::cos(angle);
        y += p.arms[k].links[j].length * std::sin(angle);
        EXPECT_NEAR(c[arm + names[j] + ".x"][i], x, 1e-12) << arm << names[j] << " at row " << i;
        EXPECT_NEAR(c[arm + names[j] + ".y"][i], y, 1e-12) << arm << names[j] << " at row " << i;
      }
    }
    // Corner 3 is the front right: (+w/2, +d/2) in the base frame.
    EXPECT_NEAR(c["base.corner3.x"][i], xb + ct * p.base.width / 2 - st * p.base.depth / 2, 1e-12);
    EXPECT_NEAR(c["base.corner3.y"][i], yb + st * p.base.width / 2 + ct * p.base.depth / 2, 1e-12);
  }
  // The tips start at (-+0.2452, 0.3365) (docs/MODEL.md §2) and the first contact closes the 0.0452 m gap.
  EXPECT_NEAR(c["arm1.tip.x"][0], -0.2452, 5e-4);
  EXPECT_NEAR(c["arm2.tip.x"][0], 0.2452, 5e-4);
  EXPECT_NEAR(c["arm1.tip.y"][0], 0.3365, 5e-4);
  EXPECT_EQ(c["contact1"][0] + c["contact2"][0], 0.0);
  EXPECT_EQ(*std::max_element(c["contact2"].begin(), c["contact2"].end()), 1.0);
  EXPECT_EQ(c["impacts1"].back(), summary.impacts[0]);
  EXPECT_EQ(c["impacts2"].back(), summary.impacts[1]);
  EXPECT_EQ(c["target.omega"].back(), summary.final_target_spin);
}

TEST(Trajectory, EveryPointReachesTheObserverAndSumsToTheSummary) {
  RunSpec spec = RunSpec::paper_case(*scenario::paper_case(3));
  spec.options.stop_when_decided = false;
  spec.options.rules.end_time = 0.6;
  Collect collect;
  DirectEngine engine;
  const auto summary = engine.run(spec, &collect);
  EXPECT_EQ(collect.points, summary.steps);
  EXPECT_EQ(collect.points, 601);  // t = 0 .. 0.6 at 1 ms
  EXPECT_GT(collect.max_force, 0.0);
  EXPECT_EQ(collect.max_force, summary.max_normal_force);
  // Without an observer the engine gives the same summary.
  const auto plain = engine.run(spec);
  EXPECT_EQ(plain.verdict.reason, summary.verdict.reason);
  EXPECT_EQ(plain.final_target_spin, summary.final_target_spin);
}

TEST(Trajectory, TheLastPointIsWrittenEvenOffTheOutputGrid) {
  ScratchDir dir("trajectory");
  RunSpec spec = RunSpec::paper_case(*scenario::paper_case(3));
  support::set(spec, "controller.capture.rule", 0);  // simultaneous touch: stops at 0.183 s
  support::set(spec, "plant.init.target.dx", 0.0);  // Table 2's midpoint: both hands touch at once
  TrajectoryCsv csv(dir / "t.csv", 0.05);
  DirectEngine engine;
  const auto summary = engine.run(spec, &csv);
  csv.commit();
  auto c = read_columns(dir / "t.csv");
  EXPECT_EQ(c["time"], (std::vector<double>{0, 0.05, 0.1, 0.15, summary.end_time}));
  EXPECT_EQ(csv.rows_written(), 5);
  EXPECT_EQ(trajectory_columns().front(), "time");
  EXPECT_EQ(c.size(), trajectory_columns().size());
}

TEST(Trajectory, AnInvalidSpecIsRefusedBeforeAnyStep) {
  RunSpec spec;
  support::set(spec, "contact.contact.damping", -1.0);
  Collect collect;
  DirectEngine engine;
  EXPECT_THROW((void)engine.run(spec, &collect), std::invalid_argument);
  EXPECT_EQ(collect.points, 0);
}
