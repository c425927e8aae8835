// Grid files: lists, ranges, comments; the cartesian product and its run ids; errors with the
// file and line; the paper's 660-run grid.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "dualcap/sweep/design.hpp"
#include "dualcap/sweep/grid.hpp"
#include "support.hpp"

using namespace dualcap::sweep;

namespace {

std::string grid_error(const std::string& text) {
  try {
    (void)parse_grid(text, "g.txt");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(accepted)";
}

}  // namespace

TEST(Grid, ListsRangesAndCommentsParse) {
  const Grid g = parse_grid(
      "# a comment line\n"
      "\n"
      "controller.control.tracking_angle = 90:45:5   # descending\n"
      "contact.contact.friction=0.1, 0.2 ,0.3\n"
      "V_h = 0.05:0.30:0.05\r\n"
      "plant.solver.method = 1\n",
      "g.txt");
  ASSERT_EQ(g.axes.size(), 4u);
  EXPECT_EQ(g.axes[0].parameter->name, "controller.control.tracking_angle");
  EXPECT_EQ(g.axes[0].line, 3);
  EXPECT_EQ(g.axes[0].values, (std::vector<double>{90, 85, 80, 75, 70, 65, 60, 55, 50, 45}));
  EXPECT_EQ(g.axes[1].values, (std::vector<double>{0.1, 0.2, 0.3}));
  // The stop is included although 0.05 * 5 is not 0.25 in binary; values read as typed.
  EXPECT_EQ(g.axes[2].values, (std::vector<double>{0.05, 0.1, 0.15, 0.2, 0.25, 0.3}));
  EXPECT_EQ(g.axes[3].values, (std::vector<double>{1}));
  EXPECT_EQ(g.size(), 10u * 3u * 6u * 1u);
}

TEST(Grid, RangesStopAtOrBeforeTheStop) {
  EXPECT_EQ(range_values(1, 21, 2).size(), 11u);
  EXPECT_EQ(range_values(0, 1, 0.3), (std::vector<double>{0, 0.3, 0.6, 0.9}));
  EXPECT_EQ(range_values(5, 5, 1), (std::vector<double>{5}));
  EXPECT_EQ(range_values(45, 90, -5).front(), 45.0);  // the direction comes from start -> stop
  EXPECT_EQ(range_values(45, 90, -5).back(), 90.0);
  EXPECT_THROW((void)range_values(0, 1, 0), std::invalid_argument);
}

TEST(Grid, RunIdsCountThroughTheProductFirstLineSlowest) {
  const GridDesign design(parse_grid("contact.contact.friction = 0.1, 0.2\ncontact.contact.damping = 1, 2, 3\ncontact.contact.stiffness = 10, 20\n", "g"));
  ASSERT_EQ(design.size(), 12u);
  std::size_t id = 0;
  std::vector<double> v(3);
  for (double mu : {0.1, 0.2}) {
    for (double c : {1.0, 2.0, 3.0}) {
      for (double k : {10.0, 20.0}) {
        design.values(id++, v);
        EXPECT_EQ(v, (std::vector<double>{mu, c, k})) << "id " << id - 1;
      }
    }
  }
  EXPECT_THROW(design.values(12, v), std::out_of_range);
}

TEST(Grid, ErrorsNameTheFileAndLine) {
  EXPECT_EQ(grid_error("contact.contact.friction = 0.1\n\ncontact.contact.stifness = 1\n").substr(0, 36), "g.txt:3: unknown parameter \"contact.");
  EXPECT_EQ(grid_error("contact.contact.friction = 0.1, x\n"), "g.txt:1: contact.contact.friction: \"x\" is not a number");
  EXPECT_EQ(grid_error("# c\ncontact.contact.friction = 0.1\ncontact.contact.friction = 0.2\n"),
            "g.txt:3: contact.contact.friction already given on line 2");
  EXPECT_EQ(grid_error("contact.contact.friction 0.1\n"), "g.txt:1: expected NAME = VALUES, got \"contact.contact.friction 0.1\"");
  EXPECT_EQ(grid_error("contact.contact.friction = \n"), "g.txt:1: no values for contact.contact.friction");
  EXPECT_EQ(grid_error("contact.contact.friction = 0:1\n"), "g.txt:1: a range is start:stop:step, got \"0:1\"");
  EXPECT_EQ(grid_error("contact.contact.friction = 0:1:0\n"), "g.txt:1: range 0:1:0 needs finite numbers and a step != 0");
  EXPECT_EQ(grid_error("\n\nplant.solver.order = 1:2:0.5\n"), "g.txt:3: plant.solver.order: 0.5 is not a whole number");
  EXPECT_EQ(grid_error("plant.solver.method = 0, 0.5\n"), "g.txt:1: plant.solver.method: 0.5 is not a whole number");
  EXPECT_EQ(grid_error("# nothing\n"), "g.txt: no NAME = VALUES line");
  EXPECT_EQ(grid_error("contact.contact.friction = 0:1:1e-5\ncontact.contact.damping = 0:1:1e-5\n"), "g.txt:2: the grid has more than 10^8 runs");
}

TEST(Grid, ThePaperGridIsTheSixHundredSixtyRunsOfSection62) {
  const GridDesign design(paper_grid());
  ASSERT_EQ(design.size(), 660u);
  ASSERT_EQ(design.parameters().size(), 3u);
  EXPECT_EQ(design.parameters()[0]->name, "controller.control.tracking_angle");
  EXPECT_EQ(design.parameters()[1]->name, "controller.control.speed_ratio");
  EXPECT_EQ(design.parameters()[2]->name, "V_h");
  // Independently: theta_h 90 - 5 i, K_h 1 + 2 j, V_h 0.05 (k + 1).
  std::vector<double> v(3);
  std::size_t id = 0;
  for (int i = 0; i < 10; ++i) {
    for (int j = 0; j < 11; ++j) {
      for (int k = 0; k < 6; ++k) {
        design.values(id++, v);
        EXPECT_EQ(v[0], 90.0 - 5.0 * i);
        EXPECT_EQ(v[1], 1.0 + 2.0 * j);
        EXPECT_NEAR(v[2], 0.05 * (k + 1), 1e-15);
      }
    }
  }
}

TEST(Grid, RunSpecAppliesTheRunsValuesToTheBase) {
  const GridDesign design(paper_grid());
  RunSpec base;
  support::set(base, "contact.contact.friction", 0.3);
  const RunSpec spec = run_spec(base, design, 659);  // the last: 45 deg, 21, 0.3 m/s
  EXPECT_NEAR(support::scenario_of(spec).control.tracking.tracking_angle, 45.0 * M_PI / 180.0, 1e-15);
  EXPECT_EQ(support::scenario_of(spec).control.tracking.speed_ratio, 21.0);
  EXPECT_EQ(support::scenario_of(spec).control.approach_speed, 0.3);
  EXPECT_EQ(support::scenario_of(spec).contact.friction, 0.3);
}
