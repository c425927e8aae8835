// Monte Carlo designs: reproducible by seed and by run id alone, the right distributions,
// distribution files with errors by line.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "dualcap/sweep/monte_carlo.hpp"

using namespace dualcap::sweep;

namespace {

constexpr const char* kFile =
    "# the spread of the target and the contact\n"
    "plant.target.inertia = uniform 0.003 0.004\n"
    "contact.contact.friction = normal 0.1 0.02\n"
    "contact.contact.stiffness = lognormal 6.8 0.2   # median e^6.8 = 898 N/m\n";

std::string distribution_error(const std::string& text) {
  try {
    (void)parse_distributions(text, "d.txt");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(accepted)";
}

std::vector<std::vector<double>> all_values(const Design& d) {
  std::vector<std::vector<double>> out(d.size(), std::vector<double>(d.parameters().size()));
  for (std::size_t id = 0; id < d.size(); ++id) d.values(id, out[id]);
  return out;
}

}  // namespace

TEST(MonteCarlo, TheSameSeedGivesTheSameRunsAnotherSeedOthers) {
  const auto dist = parse_distributions(kFile, "d.txt");
  const auto a = all_values(MonteCarloDesign(dist, 50, 42));
  const auto b = all_values(MonteCarloDesign(dist, 50, 42));
  const auto c = all_values(MonteCarloDesign(dist, 50, 43));
  EXPECT_EQ(a, b);
  std::size_t same = 0;
  for (std::size_t i = 0; i < a.size(); ++i) same += a[i] == c[i] ? 1 : 0;
  EXPECT_EQ(same, 0u);
}

TEST(MonteCarlo, ARunsValuesDependOnItsIdAloneNotOnTheOrderOrTheCount) {
  // What makes shards, resumes and threads draw the same points.
  const auto dist = parse_distributions(kFile, "d.txt");
  const MonteCarloDesign small(dist, 10, 7), large(dist, 1000, 7);
  std::vector<double> x(3), y(3);
  for (std::size_t id : {9u, 3u, 0u, 5u}) {
    small.values(id, x);
    large.values(id, y);
    EXPECT_EQ(x, y) << id;
  }
}

TEST(MonteCarlo, TheGeneratorIsTheStandardsMt19937_64) {
  // The standard fixes the 10000th output of a default-seeded mt19937_64; our transforms sit on it.
  std::mt19937_64 rng;
  rng.discard(9999);
  EXPECT_EQ(rng(), 9981545732273789042ULL);
  std::mt19937_64 a(5), b(5);
  EXPECT_EQ(uniform01(a), static_cast<double>(b() >> 11) * 0x1.0p-53);
}

TEST(MonteCarlo, DrawsFollowTheirDistributions) {
  const auto dist = parse_distributions(kFile, "d.txt");
  constexpr std::size_t n = 20000;
  const auto v = all_values(MonteCarloDesign(dist, n, 1));
  double mean[3] = {0, 0, 0}, square[3] = {0, 0, 0};
  std::vector<double> log_k;
  for (const auto& run : v) {
    EXPECT_GE(run[0], 0.003);
    EXPECT_LT(run[0], 0.004);
    EXPECT_GT(run[2], 0.0);
    for (int i = 0; i < 3; ++i) {
      const double x = i == 2 ? std::log(run[2]) : run[i];
      mean[i] += x / n;
      square[i] += x * x / n;
    }
  }
  const auto sd = [&](int i) { return std::sqrt(square[i] - mean[i] * mean[i]); };
  // Uniform on [a, b): mean (a + b) / 2, sd (b - a) / sqrt(12); tolerances ~4 standard errors.
  EXPECT_NEAR(mean[0], 0.0035, 4 * 0.001 / std::sqrt(12.0 * n));
  EXPECT_NEAR(sd(0), 0.001 / std::sqrt(12.0), 0.001 * 0.01);
  EXPECT_NEAR(mean[1], 0.1, 4 * 0.02 / std::sqrt(double(n)));
  EXPECT_NEAR(sd(1), 0.02, 0.02 * 0.03);
  EXPECT_NEAR(mean[2], 6.8, 4 * 0.2 / std::sqrt(double(n)));  // ln of a lognormal is normal
  EXPECT_NEAR(sd(2), 0.2, 0.2 * 0.03);
}

TEST(MonteCarlo, DistributionFilesRefuseWhatCannotBeDrawn) {
  EXPECT_EQ(distribution_error("plant.target.mass = uniform 2 1\n"), "d.txt:1: uniform needs low <= high, got 2 > 1");
  EXPECT_EQ(distribution_error("\nplant.target.mass = normal 2 -1\n"), "d.txt:2: normal needs sigma >= 0, got -1");
  EXPECT_EQ(distribution_error("plant.target.mass = gamma 2 1\n"), "d.txt:1: unknown distribution \"gamma\" (uniform, normal or lognormal)");
  EXPECT_EQ(distribution_error("plant.target.mass = uniform 2\n"), "d.txt:1: uniform takes two numbers, got 1");
  EXPECT_EQ(distribution_error("plant.target.mass = uniform 1 x\n"), "d.txt:1: plant.target.mass: \"x\" is not a number");
  EXPECT_EQ(distribution_error("plant.solver.order = uniform 1 3\n"), "d.txt:1: plant.solver.order is not a real parameter: it cannot be drawn");
  EXPECT_EQ(distribution_error("plant.target.mass = uniform 1 2\nplant.target.mass = uniform 1 2\n"), "d.txt:2: plant.target.mass already given on line 1");
  EXPECT_EQ(distribution_error("target.mas = uniform 1 2\n").substr(0, 34), "d.txt:1: unknown parameter \"target");
  EXPECT_EQ(distribution_error("# empty\n"), "d.txt: no NAME = KIND A B line");
  EXPECT_THROW(MonteCarloDesign(parse_distributions(kFile, "d"), 0, 1), std::invalid_argument);
}

// ---- Per-cell draws (probability maps)

namespace {
GridDesign two_by_two() {
  return GridDesign(parse_grid("controller.control.tracking_angle = 65, 80\ncontroller.control.speed_ratio = 1, 7\n", "g"));
}
std::vector<Distribution> start_uncertainty() {
  return parse_distributions("plant.init.target.dx = uniform -0.001 0.001\nplant.init.target.omega = uniform 2.85 3.15\n",
                             "d");
}
}  // namespace

TEST(PerCell, EachCellRunsNTimesWithItsOwnDrawsOnTop) {
  const PerCellDesign design(two_by_two(), start_uncertainty(), 4, 11);
  ASSERT_EQ(design.size(), 16u);
  ASSERT_EQ(design.parameters().size(), 4u);
  EXPECT_EQ(design.parameters()[0]->name, "controller.control.tracking_angle");
  EXPECT_EQ(design.parameters()[3]->name, "plant.init.target.omega");
  const GridDesign grid = two_by_two();
  std::vector<double> v(4), cell(2);
  std::set<double> draws;
  for (std::size_t id = 0; id < design.size(); ++id) {
    design.values(id, v);
    grid.values(id / 4, cell);
    EXPECT_EQ(v[0], cell[0]) << id;  // run id = cell * N + draw
    EXPECT_EQ(v[1], cell[1]) << id;
    EXPECT_GE(v[2], -0.001);
    EXPECT_LT(v[2], 0.001);
    EXPECT_GE(v[3], 2.85);
    EXPECT_LT(v[3], 3.15);
    draws.insert(v[3]);
  }
  EXPECT_EQ(draws.size(), 16u) << "every run draws its own start";
  // Reproducible by seed, run by run.
  const PerCellDesign again(two_by_two(), start_uncertainty(), 4, 11);
  std::vector<double> w(4);
  again.values(13, w);
  design.values(13, v);
  EXPECT_EQ(v, w);
  EXPECT_NE(design.description(), PerCellDesign(two_by_two(), start_uncertainty(), 4, 12).description());
}

TEST(PerCell, ADrawnParameterMayNotBeAnAxisAndNeedsDraws) {
  EXPECT_THROW(PerCellDesign(two_by_two(), parse_distributions("controller.control.speed_ratio = uniform 1 2\n", "d"), 4, 1),
               std::invalid_argument);
  EXPECT_THROW(PerCellDesign(two_by_two(), start_uncertainty(), 0, 1), std::invalid_argument);
}
