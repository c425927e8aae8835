// Monte Carlo over parameter distributions, reproducible by seed.
//
// Distribution file format, one parameter per line (blank lines and text after '#' ignored):
//     target.inertia   = uniform 0.003 0.004    # a + (b - a) u, u uniform in [0, 1)
//     contact.friction = normal 0.1 0.02        # mu + sigma z, z standard normal
//     contact.stiffness = lognormal 6.8 0.2     # exp(mu + sigma z): mu, sigma of ln X (median e^mu)
// Only real parameters can be drawn. A value the scenario refuses (e.g. a negative stiffness
// drawn from a normal) makes that run fail, recorded as such; lognormal keeps a value positive.
//
// Run `id` draws from its own std::mt19937_64 (whose sequence the standard fixes), seeded by
// splitmix64(seed ^ splitmix64(id)), with our own transforms (53-bit uniform, Box-Muller): the
// std:: distributions differ between library versions. The parameters draw in file order.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "dualcap/sweep/design.hpp"

namespace dualcap::sweep {

enum class DistributionKind { uniform, normal, lognormal };

struct Distribution {
  const Parameter* parameter = nullptr;
  DistributionKind kind = DistributionKind::uniform;
  double a = 0.0;  // uniform: low;  normal / lognormal: mu
  double b = 0.0;  // uniform: high; normal / lognormal: sigma
  int line = 0;
  [[nodiscard]] double draw(std::mt19937_64& rng) const;
};

// Throws std::invalid_argument "SOURCE:LINE: reason": unknown or repeated parameter, a
// parameter that is not real, an unknown distribution, wrong number of numbers, low > high,
// sigma < 0, no distributions at all.
[[nodiscard]] std::vector<Distribution> parse_distributions(std::string_view text, std::string_view source);
[[nodiscard]] std::vector<Distribution> read_distribution_file(const std::filesystem::path& file);

// [0, 1) from the top 53 bits; standard normal by Box-Muller (two uniforms per value).
[[nodiscard]] double uniform01(std::mt19937_64& rng);
[[nodiscard]] double standard_normal(std::mt19937_64& rng);
[[nodiscard]] std::uint64_t splitmix64(std::uint64_t x) noexcept;

class MonteCarloDesign final : public Design {
 public:
  MonteCarloDesign(std::vector<Distribution> distributions, std::size_t runs, std::uint64_t seed);
  [[nodiscard]] std::span<const Parameter* const> parameters() const noexcept override { return parameters_; }
  [[nodiscard]] std::size_t size() const noexcept override { return runs_; }
  void values(std::size_t id, std::span<double> out) const override;
  [[nodiscard]] std::string description() const override;

 private:
  std::vector<Distribution> distributions_;
  std::vector<const Parameter*> parameters_;
  std::size_t runs_ = 0;
  std::uint64_t seed_ = 0;
};

// Every cell of a grid, each run N times with the distributions' draws on top (the probability
// of each outcome per cell under small uncertainties of the start). Run id = cell * N + draw:
// the cell's values from the grid, then the draws, from the same per-id stream as
// MonteCarloDesign. A distribution may not name a parameter the grid varies.
class PerCellDesign final : public Design {
 public:
  PerCellDesign(GridDesign grid, std::vector<Distribution> distributions, std::size_t per_cell, std::uint64_t seed);
  [[nodiscard]] std::span<const Parameter* const> parameters() const noexcept override { return parameters_; }
  [[nodiscard]] std::size_t size() const noexcept override { return grid_.size() * per_cell_; }
  void values(std::size_t id, std::span<double> out) const override;
  [[nodiscard]] std::string description() const override;
  [[nodiscard]] std::size_t per_cell() const noexcept { return per_cell_; }

 private:
  GridDesign grid_;
  MonteCarloDesign draws_;
  std::vector<const Parameter*> parameters_;
  std::size_t per_cell_ = 0;
};

}  // namespace dualcap::sweep
