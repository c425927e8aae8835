// A finished sweep.csv read back for the comparison with the paper: one record per run of a
// sweep over theta_h x K_h x V_h (other columns may be present and are ignored).
#pragma once

#include <array>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "dualcap/scenario/outcome.hpp"
#include "dualcap/sweep/design.hpp"

namespace dualcap::reproduction {

struct RunResult {
  std::size_t run_id = 0;           // the sweep's run id
  double tracking_angle_deg = 0.0;  // theta_h
  double speed_ratio = 0.0;         // K_h
  double approach_speed = 0.0;      // V_h, m/s
  bool failed = false;              // the run did not finish (outcome undecided)
  scenario::Outcome outcome = scenario::Outcome::undecided;
  scenario::Reason reason_kind = scenario::Reason::none;
  int arm = 0;         // the arm the reason names (1, 2), else 0
  std::string reason;  // for people only: no code reads it
  double decided_time = 0.0;  // s
  std::array<int, 2> impacts{0, 0};
  double final_target_spin = 0.0;  // rad/s
};

struct SweepResults {
  std::vector<RunResult> runs;
  // The run at a grid point (values within 1e-9), if the sweep has it.
  [[nodiscard]] std::optional<RunResult> at(double tracking_angle_deg, double speed_ratio, double approach_speed) const;
};

// nullopt for a text that is none of capture, base_collision, escape, undecided.
[[nodiscard]] std::optional<scenario::Outcome> parse_outcome(std::string_view text);

// A sweep.csv with fewer runs than its design: a sweep interrupted or still running, whose
// counts would be reported as the sweep's. The text says so in the library's words; a front end
// names its own fix (the CLI: the resume command).
class IncompleteSweepError : public std::runtime_error {
 public:
  IncompleteSweepError(std::filesystem::path file, std::size_t rows, std::size_t runs);
  [[nodiscard]] const std::filesystem::path& file() const noexcept { return file_; }
  [[nodiscard]] std::size_t rows() const noexcept { return rows_; }
  [[nodiscard]] std::size_t runs() const noexcept { return runs_; }

 private:
  std::filesystem::path file_;
  std::size_t rows_, runs_;
};

// std::runtime_error naming the file (and line) for a missing file or a header without the three
// swept parameters or the result columns; sweep::RowError (std::invalid_argument) for a row that
// is not one a sweep writes (sweep/row_check.hpp: outcome, reason, status, numbers, a cut row).
[[nodiscard]] SweepResults read_sweep_results(const std::filesystem::path& table);

// The same, for the sweep of `design`: the header and every row's parameters must be the
// design's, and every run of it must be there (IncompleteSweepError otherwise).
[[nodiscard]] SweepResults read_sweep_results(const std::filesystem::path& table, const sweep::Design& design);

}  // namespace dualcap::reproduction
