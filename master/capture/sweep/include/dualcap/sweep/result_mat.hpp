// The MATLAB files beside a case's trajectory.csv and a sweep's sweep.csv, in master::MatFile's
// layout (a struct `signals` of columns with `names`, `fields`, `units`, `descriptions`):
//   trajectory.mat  the trajectory's columns as in trajectory.csv, and a struct `summary` of the
//                   run's summary (the fields of summary.json, flattened: outcome, reason_kind,
//                   arm, reason, decided_time, end_time, steps, impacts1, impacts2,
//                   initial_target_omega, final_target_omega, final_base_omega,
//                   max_normal_force)
//   sweep.mat       the sorted table's columns as in sweep.csv: numbers as double columns (an
//                   empty field is NaN), outcome, reason_kind, reason, status and error as cells
//                   of text.
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "dualcap/master/io/mat_file.hpp"
#include "dualcap/scenario/run_summary.hpp"
#include "dualcap/sweep/sweep_table.hpp"

namespace dualcap::sweep {

// The unit and description of each trajectory column (trajectory_columns() order).
[[nodiscard]] std::vector<master::MatColumn> trajectory_mat_columns(std::vector<std::vector<double>> values);
// trajectory.mat's columns (and the summary, when the run got one) into `file`.
void write_trajectory_mat(master::MatFile& file, std::vector<std::vector<double>> values,
                          const scenario::RunSummary* summary);

// sweep.mat from the table's header and rows (sorted by run id here).
void write_sweep_mat(const std::filesystem::path& file, const std::string& header, std::vector<SweepRow> rows);

}  // namespace dualcap::sweep
