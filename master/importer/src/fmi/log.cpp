#include "dualcap/master/fmi/log.hpp"

#include <cstdio>
#include <string>
#include <utility>

namespace dualcap::master {

std::string_view to_string(LogLevel level) noexcept {
  switch (level) {
    case LogLevel::Error: return "error";
    case LogLevel::Warning: return "warning";
    case LogLevel::Info: return "info";
    case LogLevel::Debug: return "debug";
  }
  return "?";
}

std::optional<LogLevel> parse_log_level(std::string_view text) noexcept {
  for (const auto level : {LogLevel::Error, LogLevel::Warning, LogLevel::Info, LogLevel::Debug}) {
    if (text == to_string(level)) return level;
  }
  return std::nullopt;
}

LogLevel level_of(fmi2::fmi2Status status) noexcept {
  switch (status) {
    case fmi2::fmi2Warning:
    case fmi2::fmi2Discard: return LogLevel::Warning;
    case fmi2::fmi2Error:
    case fmi2::fmi2Fatal: return LogLevel::Error;
    case fmi2::fmi2OK:
    case fmi2::fmi2Pending: return LogLevel::Info;
  }
  return LogLevel::Error;  // an FMU passing an invalid status is worth seeing
}

LogSink stderr_log_sink() {
  return [](const LogRecord& record) {
    std::string line = "dualcap: [";
    line += to_string(record.level);
    line += "] ";
    if (!record.instance.empty()) line.append(record.instance).append(": ");
    if (!record.category.empty()) line.append(record.category).append(": ");
    line.append(record.message);
    line += '\n';
    std::fwrite(line.data(), 1, line.size(), stderr);  // one write: lines of threads do not interleave
  };
}

Logger::Logger(LogLevel level, LogSink sink) : level_(level), sink_(std::move(sink)) {}

void Logger::log(const LogRecord& record) const {
  if (enabled(record.level) && sink_) sink_(record);
}

}  // namespace dualcap::master
