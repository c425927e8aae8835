// Results as a MATLAB file (master::MatFile's layout: a struct `signals` of columns, "time"
// first, then the channels, with `names`, `fields`, `units` and `descriptions`). The rows are
// kept in memory and the file is written once at on_end: it replaces an existing file only
// when the run completes; a failed run leaves it as it was and keeps the rows up to the failure
// in failed_run_name(file) ("out.failed.mat"), as CsvWriter does.
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "dualcap/master/observer/observer.hpp"

namespace dualcap::master {

class MatWriter final : public Observer {
 public:
  // Nothing is created before on_end; a target that cannot be written is refused there.
  explicit MatWriter(std::filesystem::path file);

  void on_start(std::span<const Channel> channels) override;
  void on_step(double time, const Sample& sample) override;
  void on_end(double time, RunEnd how) override;
  [[nodiscard]] const std::filesystem::path& failed_rows() const noexcept { return failed_rows_; }

 private:
  std::filesystem::path file_;
  std::filesystem::path failed_rows_;
  std::vector<Channel> channels_;
  std::vector<std::vector<double>> numbers_;       // per channel ("time" first)
  std::vector<std::vector<std::string>> strings_;  // per channel; used by String channels
  bool started_ = false;
};

}  // namespace dualcap::master
