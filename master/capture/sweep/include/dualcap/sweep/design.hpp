// What a sweep runs: a numbered set of parameter points. Run ids are 0 .. size() - 1 and a run's
// values depend on its id alone, so shards, resumed sweeps and any number of threads run the
// same points.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "dualcap/sweep/grid.hpp"
#include "dualcap/sweep/parameter_table.hpp"

namespace dualcap::sweep {

// The most runs one sweep may have (a grid, Monte Carlo runs, cells times draws): 10^8 runs of
// about 20 ms each are 23 core-days, beyond what anyone runs from one command.
inline constexpr std::size_t kMaxRuns = 100'000'000;
inline constexpr const char* kMaxRunsText = "10^8";

class Design {
 public:
  virtual ~Design() = default;
  // The parameters a point sets, in the order of values() and of the sweep.csv columns.
  [[nodiscard]] virtual std::span<const Parameter* const> parameters() const noexcept = 0;
  [[nodiscard]] virtual std::size_t size() const noexcept = 0;
  // Values of run `id` (< size()), one per parameter.
  virtual void values(std::size_t id, std::span<double> out) const = 0;
  // One line that identifies the design (written to sweep.json, compared on --resume).
  [[nodiscard]] virtual std::string description() const = 0;
};

// The cartesian product of a Grid, first axis slowest.
class GridDesign final : public Design {
 public:
  explicit GridDesign(Grid grid);
  [[nodiscard]] std::span<const Parameter* const> parameters() const noexcept override { return parameters_; }
  [[nodiscard]] std::size_t size() const noexcept override { return size_; }
  void values(std::size_t id, std::span<double> out) const override;
  [[nodiscard]] std::string description() const override;
  [[nodiscard]] const Grid& grid() const noexcept { return grid_; }

 private:
  Grid grid_;
  std::vector<const Parameter*> parameters_;
  std::size_t size_ = 0;
};

// The values of run `id` applied to a copy of `base`.
[[nodiscard]] RunSpec run_spec(const RunSpec& base, const Design& design, std::size_t id);

}  // namespace dualcap::sweep
