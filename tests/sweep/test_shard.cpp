// Shards: K/N slices cover every run id exactly once, whatever N and the sweep's size.
#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "dualcap/sweep/shard.hpp"

using namespace dualcap::sweep;

TEST(Shard, SlicesCoverEachIdExactlyOnce) {
  for (std::size_t total : {0u, 1u, 7u, 660u}) {
    for (std::size_t n : {1u, 2u, 3u, 7u, 16u, 1000u}) {
      std::vector<int> owners(total, 0);
      std::size_t counted = 0;
      for (std::size_t k = 1; k <= n; ++k) {
        const Shard shard{k, n};
        std::size_t selected = 0;
        for (std::size_t id = 0; id < total; ++id) {
          if (shard.selects(id)) {
            ++owners[id];
            ++selected;
          }
        }
        EXPECT_EQ(shard.size_of(total), selected) << k << "/" << n << " of " << total;
        counted += selected;
      }
      EXPECT_EQ(counted, total);
      for (std::size_t id = 0; id < total; ++id) EXPECT_EQ(owners[id], 1) << "id " << id << " with N = " << n;
    }
  }
}

TEST(Shard, ParsesKOverN) {
  const Shard s = parse_shard("3/16").value();
  EXPECT_EQ(s.index, 3u);
  EXPECT_EQ(s.count, 16u);
  EXPECT_EQ(s.text(), "3/16");
  EXPECT_TRUE(s.selects(2));
  EXPECT_TRUE(s.selects(18));
  EXPECT_FALSE(s.selects(3));
  for (const char* bad : {"0/4", "5/4", "1/0", "1", "a/b", "1/4x", "-1/4", "/4", ""}) {
    EXPECT_FALSE(parse_shard(bad)) << bad;
  }
}
