#include "dualcap/master/observer/recorder.hpp"

#include <stdexcept>

namespace dualcap::master {

void Recorder::on_start(std::span<const Channel> channels) {
  channels_.assign(channels.begin(), channels.end());
  times_.clear();
  numbers_.assign(channels_.size(), {});
  strings_.assign(channels_.size(), {});
  end_.reset();
}

void Recorder::on_step(double time, const Sample& sample) {
  times_.push_back(time);
  for (std::size_t c = 0; c < channels_.size(); ++c) {
    if (channels_[c].is_string()) {
      strings_[c].emplace_back(sample.string(c));
    } else {
      numbers_[c].push_back(sample.number(c));
    }
  }
}

void Recorder::on_end(double, RunEnd how) { end_ = how; }

std::size_t Recorder::index(std::string_view channel, bool want_string) const {
  for (std::size_t c = 0; c < channels_.size(); ++c) {
    if (channels_[c].name == channel) {
      if (channels_[c].is_string() != want_string) {
        throw std::invalid_argument("recorder: channel \"" + std::string(channel) + "\" is " +
                                    (want_string ? "not a string" : "a string"));
      }
      return c;
    }
  }
  throw std::invalid_argument("recorder: no channel \"" + std::string(channel) + "\"");
}

const std::vector<double>& Recorder::numbers(std::string_view channel) const {
  return numbers_[index(channel, false)];
}

const std::vector<std::string>& Recorder::strings(std::string_view channel) const {
  return strings_[index(channel, true)];
}

}  // namespace dualcap::master
