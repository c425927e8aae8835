#include "dualcap/sweep/trajectory_csv.hpp"

#include <array>
#include <cerrno>
#include <cmath>
#include <stdexcept>
#include <system_error>

#include "text.hpp"

namespace dualcap::sweep {
namespace {

constexpr std::array<const char*, 12> kPositions{
    "base.x", "base.y", "base.theta", "arm1.q1", "arm1.q2", "arm1.q3",
    "arm2.q1", "arm2.q2", "arm2.q3", "target.x", "target.y", "target.theta"};
constexpr std::array<const char*, 12> kRates{
    "base.vx", "base.vy", "base.omega", "arm1.qd1", "arm1.qd2", "arm1.qd3",
    "arm2.qd1", "arm2.qd2", "arm2.qd3", "target.vx", "target.vy", "target.omega"};
constexpr const char* kJoints[2][4][2]{
    {{"arm1.shoulder.x", "arm1.shoulder.y"}, {"arm1.elbow.x", "arm1.elbow.y"},
     {"arm1.wrist.x", "arm1.wrist.y"}, {"arm1.tip.x", "arm1.tip.y"}},
    {{"arm2.shoulder.x", "arm2.shoulder.y"}, {"arm2.elbow.x", "arm2.elbow.y"},
     {"arm2.wrist.x", "arm2.wrist.y"}, {"arm2.tip.x", "arm2.tip.y"}}};
constexpr const char* kCorners[4][2]{{"base.corner1.x", "base.corner1.y"}, {"base.corner2.x", "base.corner2.y"},
                                     {"base.corner3.x", "base.corner3.y"}, {"base.corner4.x", "base.corner4.y"}};

// The single list of columns: the header and every row are both written through it.
template <class Visit>
void for_each_column(const TrajectoryRow& row, Visit&& visit) {
  visit("time", row.time);
  static_assert(kPositions.size() == TrajectoryRow::kCoordinates);
  for (int i = 0; i < TrajectoryRow::kCoordinates; ++i) visit(kPositions[i], row.q[i]);
  for (int i = 0; i < TrajectoryRow::kCoordinates; ++i) visit(kRates[i], row.qdot[i]);
  for (int k = 0; k < TrajectoryRow::kArms; ++k) {
    for (int p = 0; p < TrajectoryRow::kArmPoints; ++p) {
      visit(kJoints[k][p][0], row.joints[k][p].x);
      visit(kJoints[k][p][1], row.joints[k][p].y);
    }
  }
  for (int c = 0; c < 4; ++c) {
    visit(kCorners[c][0], row.base_corners[c].x);
    visit(kCorners[c][1], row.base_corners[c].y);
  }
  visit("contact1", row.in_contact[0] ? 1.0 : 0.0);
  visit("contact2", row.in_contact[1] ? 1.0 : 0.0);
  visit("normal_force1", row.normal_force[0]);
  visit("normal_force2", row.normal_force[1]);
  visit("base_distance", row.base_distance);
  visit("phase", static_cast<double>(row.phase));
  visit("impacts1", static_cast<double>(row.impacts[0]));
  visit("impacts2", static_cast<double>(row.impacts[1]));
}

}  // namespace

std::vector<std::string> trajectory_columns() {
  std::vector<std::string> names;
  for_each_column(TrajectoryRow{}, [&](const char* name, double) { names.emplace_back(name); });
  return names;
}

namespace {

// Checked before anything is written, so that the interval's own error comes first.
double checked_interval(double output_interval) {
  if (!(output_interval >= 0.0)) {
    throw std::invalid_argument("output interval must be >= 0 (got " + std::to_string(output_interval) + ")");
  }
  return output_interval;
}

// Throws (allocating only then) at the first infinite or NaN column of `row`.
void require_finite(const TrajectoryRow& row) {
  for_each_column(row, [&](const char* name, double value) {
    if (std::isfinite(value)) return;
    throw std::runtime_error(std::string("\"") + name + "\" is " + text::number(value) + " at t = " + text::number(row.time) +
                             " s: the run is stopped there; check the parameters for values " +
                             "out of their physical range");
  });
}

}  // namespace

TrajectoryCsv::TrajectoryCsv(const std::filesystem::path& file, double output_interval)
    : file_(file), out_(file_), interval_(checked_interval(output_interval)) {
  bool first = true;
  for_each_column(TrajectoryRow{}, [&](const char* name, double) {
    if (!first) out_.put(',');
    first = false;
    out_.put_quoted(name);
  });
  out_.end_row();
}

void TrajectoryCsv::keep_columns(std::vector<std::vector<double>>* columns) {
  kept_ = columns;
  if (kept_ != nullptr) kept_->assign(trajectory_columns().size(), {});
}

void TrajectoryCsv::write(const TrajectoryRow& row) {
  bool first = true;
  for_each_column(row, [&](const char*, double value) {
    if (!first) out_.put(',');
    first = false;
    out_.put_number(value);
  });
  out_.end_row();
  if (kept_ != nullptr) {
    std::size_t c = 0;
    for_each_column(row, [&](const char*, double value) { (*kept_)[c++].push_back(value); });
  }
  ++rows_;
}

void TrajectoryCsv::on_point(const TrajectoryRow& row) {
  require_finite(row);
  // Half a microsecond of slack: points lie on an integer tick grid, the interval may not.
  if (rows_ == 0 || row.time >= next_time_ - 5e-7) {
    write(row);
    next_time_ = rows_ == 1 ? row.time + interval_ : next_time_ + interval_;
    last_written_ = true;
  } else {
    last_ = row;
    last_written_ = false;
  }
}

void TrajectoryCsv::finish() {
  if (file_.committed()) return;
  if (!last_written_) write(last_);
  last_written_ = true;
  out_.flush();
  file_.close();
}

void TrajectoryCsv::commit() {
  finish();
  file_.commit();
}

std::filesystem::path TrajectoryCsv::commit_failed_run() {
  finish();
  return file_.commit_failed_run();
}

}  // namespace dualcap::sweep
