// A deterministic slice of a sweep for one machine of many (Slurm job arrays, GNU parallel):
// shard K of N runs the ids with id % N == K - 1, so the N shards cover every id exactly once.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace dualcap::sweep {

struct Shard {
  std::size_t index = 1;  // K, 1-based (as SLURM_ARRAY_TASK_ID 1..N)
  std::size_t count = 1;  // N

  [[nodiscard]] bool selects(std::size_t id) const noexcept { return id % count == index - 1; }
  [[nodiscard]] std::size_t size_of(std::size_t total) const noexcept;  // ids it selects of 0..total-1
  [[nodiscard]] std::string text() const;                             // "K/N"
};

// "K/N" with 1 <= K <= N; nullopt otherwise (the caller says which of its settings it was).
[[nodiscard]] std::optional<Shard> parse_shard(std::string_view text);

}  // namespace dualcap::sweep
