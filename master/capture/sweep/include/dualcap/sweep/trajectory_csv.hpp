// trajectory.csv of a case, in the form of the FMI cross-check (and master::CsvWriter): a header
// with "time" first and the quoted channel names, then one row per output point, numbers as
// the shortest round-trip text (bit for bit). Columns: the base, joint angles and target (positions and rates), the drawing points
// (shoulder, elbow, wrist, tip-sphere centre of each arm; base corners), contact flags, normal
// forces, target-base distance, sequence phase and impact counts.
//
// Written through master::AtomicFile: the file appears (or replaces an earlier one) at commit()
// only, or goes to trajectory.failed.csv with commit_failed_run(). A point with an infinite or
// NaN value ends the run with an error naming the column and the time.
//
// Formatted on the run's thread, unlike simulate's CsvWriter to a file: a sweep already runs a
// case on every core (a writer thread per case would take time from another case), and a
// trajectory has a row every 5 ms by default, not every step.
#pragma once

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "dualcap/master/io/atomic_file.hpp"
#include "dualcap/master/io/text_out.hpp"
#include "dualcap/sweep/run_engine.hpp"

namespace dualcap::sweep {

// The channel names in column order ("time" first).
[[nodiscard]] std::vector<std::string> trajectory_columns();

class TrajectoryCsv final : public RunObserver {
 public:
  // output_interval: time between rows, s (0: every communication point). The first point and
  // the last point seen are always written. Throws std::runtime_error if the file cannot be made.
  // A point with a non-finite value: std::runtime_error naming the column and the time.
  TrajectoryCsv(const std::filesystem::path& file, double output_interval);

  void on_point(const TrajectoryRow& row) override;
  // Writes the last point if it was not yet and closes the file without putting it in place;
  // std::runtime_error on a write error.
  void finish();
  // finish(), then the file in place (master::AtomicFile::commit); without it nothing is written.
  void commit();
  // finish(), then the rows in trajectory.failed.csv, the earlier trajectory.csv left as it was.
  std::filesystem::path commit_failed_run();
  [[nodiscard]] long rows_written() const noexcept { return rows_; }
  // Also keeps every row written, one vector per column (trajectory_columns() order), in
  // `columns` (for trajectory.mat); nullptr: none. Keeping allocates as the rows come.
  void keep_columns(std::vector<std::vector<double>>* columns);

 private:
  void write(const TrajectoryRow& row);

  master::AtomicFile file_;
  master::TextOut out_;
  std::vector<std::vector<double>>* kept_ = nullptr;
  double interval_ = 0.0;
  double next_time_ = 0.0;
  long rows_ = 0;
  TrajectoryRow last_;
  bool last_written_ = true;
};

}  // namespace dualcap::sweep
