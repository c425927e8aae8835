// Observers see a run without sitting in its loop: the algorithm calls on_start once with the
// recorded channels, on_step at every output point with a view of the values, on_end once. The
// view points into the simulation's own buffers (no copy, no allocation), valid during the call.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <string_view>

#include "dualcap/master/model/model_description.hpp"

namespace dualcap::master {

// One recorded signal. Numbers (Real, Integer, Enumeration, Boolean as 0/1) and strings live in
// two arrays of a Sample; `slot` is the channel's index in its array.
struct Channel {
  std::string name;  // as in the model description (component.variable in a system)
  model::VariableType type = model::VariableType::Real;
  std::string unit;
  std::size_t slot = 0;
  // The variable's, for result files that keep it (.mat). The initializer lets brace
  // initializations that end at `slot` leave it empty without a missing-initializer warning.
  std::string description{};

  [[nodiscard]] bool is_string() const noexcept { return type == model::VariableType::String; }
};

struct Sample {
  std::span<const Channel> channels;
  std::span<const double> numbers;
  std::span<const std::string_view> strings;

  [[nodiscard]] double number(std::size_t channel) const { return numbers[channels[channel].slot]; }
  [[nodiscard]] std::string_view string(std::size_t channel) const {
    return strings[channels[channel].slot];
  }
};

// Stopped: an observer asked for the end before the stop time (its question was answered).
enum class RunEnd { Completed, Failed, Stopped };

class Observer {
 public:
  virtual ~Observer() = default;
  virtual void on_start(std::span<const Channel> channels) = 0;
  virtual void on_step(double time, const Sample& sample) = 0;
  // Called after on_start in every case, also when the run fails (then before the error
  // propagates), with the time of the last output point.
  virtual void on_end(double time, RunEnd how) = 0;
  // Asked after every on_step: true ends the run there (RunEnd::Stopped), e.g. once a run's
  // outcome is decided. Must not allocate.
  [[nodiscard]] virtual bool stop_requested() const noexcept { return false; }
};

}  // namespace dualcap::master
