#include "dualcap/master/observer/mat_writer.hpp"

#include "dualcap/master/io/mat_file.hpp"

namespace dualcap::master {

MatWriter::MatWriter(std::filesystem::path file) : file_(std::move(file)) {}

void MatWriter::on_start(std::span<const Channel> channels) {
  started_ = true;
  channels_.assign(channels.begin(), channels.end());
  numbers_.assign(channels.size() + 1, {});
  strings_.assign(channels.size() + 1, {});
}

void MatWriter::on_step(double time, const Sample& sample) {
  numbers_[0].push_back(time);
  for (std::size_t c = 0; c < channels_.size(); ++c) {
    if (sample.channels[c].is_string()) {
      strings_[c + 1].emplace_back(sample.string(c));
    } else {
      numbers_[c + 1].push_back(sample.number(c));
    }
  }
}

void MatWriter::on_end(double, RunEnd how) {
  if (!started_) return;
  std::vector<MatColumn> columns(channels_.size() + 1);
  columns[0] = {"time", "s", "communication point", false, std::move(numbers_[0]), {}};
  for (std::size_t c = 0; c < channels_.size(); ++c) {
    const Channel& channel = channels_[c];
    columns[c + 1] = {channel.name, channel.unit, channel.description, channel.is_string(), std::move(numbers_[c + 1]),
                      std::move(strings_[c + 1])};
  }
  MatFile file(file_);
  file.write_columns(columns);
  if (how == RunEnd::Failed) {
    failed_rows_ = file.commit_failed_run();
  } else {
    file.commit();
  }
}

}  // namespace dualcap::master
