// trajectory.csv of a case, in the form of the FMI cross-check (and master::CsvWriter): a header
// with "time" first and the quoted channel names, then one row per output point, numbers as
// %.17g. Columns: the base, joint angles and target (positions and rates), the drawing points
// (shoulder, elbow, wrist, tip-sphere centre of each arm; base corners), contact flags, normal
// forces, target-base distance, sequence phase and impact counts.
#pragma once

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "dualcap/sweep/run_engine.hpp"

namespace dualcap::sweep {

// The channel names in column order ("time" first).
[[nodiscard]] std::vector<std::string> trajectory_columns();

class TrajectoryCsv final : public RunObserver {
 public:
  // output_interval: time between rows, s (0: every communication point). The first point and
  // the last point seen are always written. Throws std::runtime_error if the file cannot be made.
  TrajectoryCsv(const std::filesystem::path& file, double output_interval);

  void on_point(const scenario::RunSignals& signals, const TrajectoryRow& row) override;
  // Writes the last point if it was not yet, flushes; std::runtime_error on a write error.
  void finish();
  [[nodiscard]] long rows_written() const noexcept { return rows_; }

 private:
  struct FileCloser {
    void operator()(std::FILE* file) const noexcept { std::fclose(file); }
  };
  void write(const TrajectoryRow& row);

  std::unique_ptr<std::FILE, FileCloser> file_;
  std::string label_;
  double interval_ = 0.0;
  double next_time_ = 0.0;
  long rows_ = 0;
  TrajectoryRow last_;
  bool last_written_ = true;
};

}  // namespace dualcap::sweep
