// An in-memory observer: every output point of every channel, for tests and sweeps that want
// the trajectory without a file.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "dualcap/master/observer/observer.hpp"

namespace dualcap::master {

class Recorder final : public Observer {
 public:
  void on_start(std::span<const Channel> channels) override;
  void on_step(double time, const Sample& sample) override;
  void on_end(double time, RunEnd how) override;

  [[nodiscard]] const std::vector<Channel>& channels() const noexcept { return channels_; }
  [[nodiscard]] const std::vector<double>& times() const noexcept { return times_; }
  // Throws std::invalid_argument naming the channel when it was not recorded (or is a string).
  [[nodiscard]] const std::vector<double>& numbers(std::string_view channel) const;
  [[nodiscard]] const std::vector<std::string>& strings(std::string_view channel) const;
  [[nodiscard]] std::optional<RunEnd> end() const noexcept { return end_; }

 private:
  [[nodiscard]] std::size_t index(std::string_view channel, bool want_string) const;

  std::vector<Channel> channels_;
  std::vector<double> times_;
  std::vector<std::vector<double>> numbers_;       // per channel (empty for string channels)
  std::vector<std::vector<std::string>> strings_;  // per channel (empty for number channels)
  std::optional<RunEnd> end_;
};

}  // namespace dualcap::master
