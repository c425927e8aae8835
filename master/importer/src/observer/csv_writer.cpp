#include "dualcap/master/observer/csv_writer.hpp"

namespace dualcap::master {

CsvWriter::CsvWriter(const std::filesystem::path& file)
    : owned_(std::make_unique<AtomicFile>(file)), out_(*owned_) {}

CsvWriter::CsvWriter(std::FILE* stream, std::string label) : out_(stream, std::move(label)) {}

void CsvWriter::on_start(std::span<const Channel> channels) {
  started_ = true;
  channel_count_ = channels.size();
  out_.put_quoted("time");
  for (const auto& channel : channels) {
    out_.put(',');
    out_.put_quoted(channel.name);
  }
  out_.end_row();
}

void CsvWriter::on_step(double time, const Sample& sample) {
  out_.put_number(time);
  for (std::size_t c = 0; c < channel_count_; ++c) {
    out_.put(',');
    if (sample.channels[c].is_string()) {
      out_.put_quoted(sample.string(c));
    } else {
      out_.put_number(sample.number(c));
    }
  }
  // Checked: a full block, or every row to a pipe (EPIPE from a closed reader, SIGPIPE
  // ignored), throws here and stops the run.
  out_.end_row();
}

void CsvWriter::on_end(double, RunEnd how) {
  if (owned_) {
    if (!started_ || owned_->committed()) return;
    out_.flush();
    if (how == RunEnd::Failed) {
      failed_rows_ = owned_->commit_failed_run();
    } else {
      owned_->commit();
    }
    return;
  }
  out_.flush_stream();
}

}  // namespace dualcap::master
