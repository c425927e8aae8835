// Shards of a sweep merged: the table of the whole sweep; duplicates, gaps and shards of
// different sweeps refused.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "dualcap/sweep/merge.hpp"
#include "support.hpp"

using namespace dualcap::sweep;
using support::ScratchDir;

namespace {

using Paths = std::vector<std::filesystem::path>;

std::string merge_error(const std::filesystem::path& out, const std::vector<std::filesystem::path>& shards) {
  try {
    (void)merge_tables(out, shards);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(merged)";
}

class Merge : public ::testing::Test {
 protected:
  void SetUp() override {
    full_ = support::read_text(run_sweep(support::small_sweep(dir_ / "full", 2)).table);
    for (std::size_t k = 1; k <= 3; ++k) {
      SweepSettings s = support::small_sweep(dir_ / ("shard" + std::to_string(k)), 1);
      s.shard = Shard{k, 3};
      const SweepReport r = run_sweep(s);
      EXPECT_EQ(r.ran, s.shard.size_of(8));
      shards_.push_back(r.table);
    }
  }
  ScratchDir dir_{"merge"};
  std::string full_;
  std::vector<std::filesystem::path> shards_;
};

}  // namespace

TEST_F(Merge, ShardsMergeToTheFullSweep) {
  // Shard 2/3 holds ids 1, 4, 7.
  const auto rows = support::lines_of(support::read_text(shards_[1]));
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[1].substr(0, 2), "1,");
  EXPECT_EQ(rows[3].substr(0, 2), "7,");
  const MergeReport r = merge_tables(dir_ / "merged" / "sweep.csv", Paths{shards_[2], shards_[0], shards_[1]});
  EXPECT_EQ(r.rows, 8u);
  EXPECT_EQ(r.expected_runs, 8u);
  EXPECT_TRUE(r.notes.empty());
  EXPECT_EQ(support::without_wall_time(support::read_text(dir_ / "merged" / "sweep.csv")), support::without_wall_time(full_));
  // The merged directory reads as the sweep made on one machine.
  EXPECT_EQ(support::read_text(dir_ / "merged" / "sweep.json"), support::read_text(dir_ / "full" / "sweep.json"));
}

TEST_F(Merge, DuplicateAndMissingRunsAreRefused) {
  const std::string twice = merge_error(dir_ / "m.csv", {shards_[0], shards_[1], shards_[2], shards_[1]});
  EXPECT_NE(twice.find("run id 1 is in both"), std::string::npos) << twice;
  const std::string gap = merge_error(dir_ / "m.csv", {shards_[0], shards_[2]});
  EXPECT_EQ(gap, "3 of 8 runs missing from the shards: 1, 4, 7");
  EXPECT_FALSE(std::filesystem::exists(dir_ / "m.csv"));
}

TEST_F(Merge, ShardsOfDifferentSweepsAreRefused) {
  SweepSettings other = support::small_sweep(dir_ / "other", 1);
  other.shard = Shard{2, 3};
  other.assignments.push_back("contact.contact.friction=0.2");
  const SweepReport r = run_sweep(other);
  const std::string message = merge_error(dir_ / "m.csv", {shards_[0], r.table, shards_[2]});
  EXPECT_NE(message.find("describe different sweeps"), std::string::npos) << message;
}

TEST_F(Merge, WithoutManifestsTheExpectedCountComesFromTheCaller) {
  for (std::size_t k = 1; k <= 3; ++k) std::filesystem::remove(dir_ / ("shard" + std::to_string(k)) / "sweep.json");
  const MergeReport guessed = merge_tables(dir_ / "a.csv", Paths{shards_[0], shards_[1], shards_[2]});
  EXPECT_EQ(guessed.expected_runs, 8u);
  EXPECT_EQ(guessed.notes.size(), 2u);  // the ids, and the parameter columns, unchecked against a design
  EXPECT_THROW((void)merge_tables(dir_ / "b.csv", Paths{shards_[0], shards_[1], shards_[2]}, 9), std::invalid_argument);
}
