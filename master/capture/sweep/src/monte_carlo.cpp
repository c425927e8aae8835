#include "dualcap/sweep/monte_carlo.hpp"

#include <algorithm>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "design_lines.hpp"
#include "text.hpp"

namespace dualcap::sweep {
namespace {

const char* kind_name(DistributionKind kind) {
  switch (kind) {
    case DistributionKind::uniform: return "uniform";
    case DistributionKind::normal: return "normal";
    case DistributionKind::lognormal: return "lognormal";
  }
  return "?";
}

// cells * per_cell, refused (before anything is drawn) when it is 0 or above the runs limit.
std::size_t checked_per_cell_runs(std::size_t cells, std::size_t per_cell) {
  if (per_cell == 0) throw std::invalid_argument("--per-cell: the number of draws per cell must be > 0");
  if (cells == 0 || per_cell > kMaxRuns / cells) {
    throw std::invalid_argument("--per-cell " + std::to_string(per_cell) + ": " + std::to_string(cells) + " cells times " +
                                std::to_string(per_cell) + " draws are more than a sweep's limit of " + kMaxRunsText +
                                " runs (at most " + std::to_string(kMaxRuns / std::max<std::size_t>(cells, 1)) +
                                " draws per cell)");
  }
  return cells * per_cell;
}

}  // namespace

std::uint64_t splitmix64(std::uint64_t x) noexcept {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

double standard_normal(std::mt19937_64& rng) {
  const double u1 = 1.0 - uniform01(rng);  // (0, 1]: the logarithm stays finite
  const double u2 = uniform01(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

double Distribution::draw(std::mt19937_64& rng) const {
  switch (kind) {
    case DistributionKind::uniform: return a + (b - a) * uniform01(rng);
    case DistributionKind::normal: return a + b * standard_normal(rng);
    case DistributionKind::lognormal: return std::exp(a + b * standard_normal(rng));
  }
  return 0.0;
}

std::vector<Distribution> parse_distributions(std::string_view content, std::string_view source) {
  std::vector<Distribution> result;
  for (const DesignLine& line : design_lines(content, source, "NAME = KIND A B")) {
    const int line_number = line.number;
    Distribution d;
    d.line = line_number;
    d.parameter = line.parameter;
    const Parameter& p = *d.parameter;
    if (p.kind != ValueKind::real) text::fail_at(source, line_number, p.name + " is not a real parameter: it cannot be drawn");
    std::vector<std::string_view> words;
    for (std::string_view w : text::split(line.value, ' ')) {
      if (!w.empty()) words.push_back(w);
    }
    if (words.empty()) text::fail_at(source, line_number, "no distribution for " + p.name);
    if (words[0] == "uniform") {
      d.kind = DistributionKind::uniform;
    } else if (words[0] == "normal") {
      d.kind = DistributionKind::normal;
    } else if (words[0] == "lognormal") {
      d.kind = DistributionKind::lognormal;
    } else {
      text::fail_at(source, line_number, "unknown distribution \"" + std::string(words[0]) + "\" (uniform, normal or lognormal)");
    }
    if (words.size() != 3) text::fail_at(source, line_number, std::string(words[0]) + " takes two numbers, got " + std::to_string(words.size() - 1));
    try {
      d.a = parse_value(p, words[1]);
      d.b = parse_value(p, words[2]);
    } catch (const std::invalid_argument& e) {
      text::fail_at(source, line_number, e.what());
    }
    if (d.kind == DistributionKind::uniform && d.a > d.b) {
      text::fail_at(source, line_number, "uniform needs low <= high, got " + text::number(d.a) + " > " + text::number(d.b));
    }
    if (d.kind != DistributionKind::uniform && d.b < 0.0) {
      text::fail_at(source, line_number, std::string(words[0]) + " needs sigma >= 0, got " + text::number(d.b));
    }
    result.push_back(d);
  }
  if (result.empty()) throw std::invalid_argument(std::string(source) + ": no NAME = KIND A B line");
  return result;
}

std::vector<Distribution> read_distribution_file(const std::filesystem::path& file) {
  return parse_distributions(text::read_file(file), file.string());
}

MonteCarloDesign::MonteCarloDesign(std::vector<Distribution> distributions, std::size_t runs, std::uint64_t seed)
    : distributions_(std::move(distributions)), runs_(runs), seed_(seed) {
  if (distributions_.empty()) throw std::invalid_argument("Monte Carlo: no distributions");
  if (runs_ == 0) throw std::invalid_argument("Monte Carlo: the number of runs must be > 0");
  if (runs_ > kMaxRuns) {
    throw std::invalid_argument("Monte Carlo: " + std::to_string(runs_) + " runs are more than a sweep's limit of " +
                                kMaxRunsText + " runs");
  }
  for (const Distribution& d : distributions_) parameters_.push_back(d.parameter);
}

void MonteCarloDesign::values(std::size_t id, std::span<double> out) const {
  if (id >= runs_) throw std::out_of_range("run id " + std::to_string(id) + " of " + std::to_string(runs_) + " Monte Carlo runs");
  std::mt19937_64 rng(splitmix64(seed_ ^ splitmix64(static_cast<std::uint64_t>(id))));
  for (std::size_t i = 0; i < distributions_.size(); ++i) out[i] = distributions_[i].draw(rng);
}

std::string MonteCarloDesign::description() const {
  std::string text = "monte-carlo; runs = " + std::to_string(runs_) + "; seed = " + std::to_string(seed_);
  for (const Distribution& d : distributions_) {
    text += "; " + d.parameter->name + " = " + kind_name(d.kind) + " " + text::number(d.a) + " " + text::number(d.b);
  }
  return text;
}

PerCellDesign::PerCellDesign(GridDesign grid, std::vector<Distribution> distributions, std::size_t per_cell,
                             std::uint64_t seed)
    : grid_(std::move(grid)), draws_(distributions, checked_per_cell_runs(grid_.size(), per_cell), seed), per_cell_(per_cell) {
  parameters_.assign(grid_.parameters().begin(), grid_.parameters().end());
  for (const Distribution& d : distributions) {
    for (const Parameter* varied : grid_.parameters()) {
      if (const auto variable = common_variable(*varied, *d.parameter)) {
        throw std::invalid_argument(std::to_string(d.line) + ": " + d.parameter->name + " sets " + *variable +
                                    ", which the grid's axis " + varied->name + " varies: it cannot also be drawn");
      }
    }
    parameters_.push_back(d.parameter);
  }
}

void PerCellDesign::values(std::size_t id, std::span<double> out) const {
  if (id >= size()) throw std::out_of_range("run id " + std::to_string(id) + " of " + std::to_string(size()) + " runs");
  const std::size_t axes = grid_.parameters().size();
  grid_.values(id / per_cell_, out.first(axes));
  draws_.values(id, out.subspan(axes));
}

std::string PerCellDesign::description() const {
  return "per-cell; draws = " + std::to_string(per_cell_) + "; " + grid_.description() + "; " + draws_.description();
}

}  // namespace dualcap::sweep
