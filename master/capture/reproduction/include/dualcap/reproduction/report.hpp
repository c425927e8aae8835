// REPRODUCTION.md: the paper's statements beside what our sweeps give, for Table 2 as printed
// and for each variant, with the outcome counts per V_h and per theta_h.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "dualcap/reproduction/statements.hpp"
#include "dualcap/reproduction/variants.hpp"

namespace dualcap::reproduction {

struct VariantResult {
  Variant variant;
  SweepResults results;
  std::vector<Finding> findings;  // evaluate_statements(results)
  Tallies tallies;                // tally(results)
  double wall_seconds = 0.0;      // of this invocation's sweep (0: results read from an earlier run)
};

[[nodiscard]] VariantResult evaluate(Variant variant, SweepResults results, double wall_seconds);

// The per-cell sweep of the default reading (dualcap reproduce's probability maps).
struct ProbabilityMaps {
  SweepResults results;      // every draw of every cell
  std::size_t per_cell = 0;  // draws per cell
  std::string draws;         // the distributions, in words
  std::string directory;     // relative to the report: sweep.csv, probabilities.csv, probability_maps.png
  double wall_seconds = 0.0;
};

struct ReportContext {
  std::string engine;     // as the sweeps ran ("fmu", "direct")
  std::string generated;  // when, UTC
  std::string grid;       // the swept grid, in words
  unsigned jobs = 0;
  std::optional<ProbabilityMaps> probability;
};

// The first result is the baseline (Table 2 as printed).
[[nodiscard]] std::string reproduction_report(const ReportContext& context, const std::vector<VariantResult>& results);

}  // namespace dualcap::reproduction
