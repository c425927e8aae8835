// Where the master's and the FMUs' log messages go. A Logger is a value held by whoever needs
// it (no global logger): many simulations with different levels can run in one process.
#pragma once

#include <functional>
#include <optional>
#include <string_view>

#include "dualcap/master/fmi/fmi2_abi.hpp"

namespace dualcap::master {

enum class LogLevel { Error = 0, Warning = 1, Info = 2, Debug = 3 };

[[nodiscard]] std::string_view to_string(LogLevel level) noexcept;
// "error", "warning", "info", "debug"; nullopt for anything else.
[[nodiscard]] std::optional<LogLevel> parse_log_level(std::string_view text) noexcept;

// The level at which a message an FMU logs with `status` is shown: fmi2OK/fmi2Pending are
// information, fmi2Warning/fmi2Discard warnings, fmi2Error/fmi2Fatal errors.
[[nodiscard]] LogLevel level_of(fmi2::fmi2Status status) noexcept;

struct LogRecord {
  LogLevel level = LogLevel::Info;
  std::string_view instance;  // empty for the master's own messages
  std::string_view category;  // the FMU's log category, may be empty
  std::string_view message;
};

using LogSink = std::function<void(const LogRecord&)>;

// Writes "dualcap: [warning] instance: category: message" lines to stderr, one write per line.
[[nodiscard]] LogSink stderr_log_sink();

class Logger {
 public:
  Logger() : Logger(LogLevel::Warning) {}
  explicit Logger(LogLevel level, LogSink sink = stderr_log_sink());

  [[nodiscard]] LogLevel level() const noexcept { return level_; }
  // Checked before any formatting: a message below the level costs one comparison.
  [[nodiscard]] bool enabled(LogLevel level) const noexcept { return level <= level_; }
  void log(const LogRecord& record) const;

 private:
  LogLevel level_;
  LogSink sink_;
};

}  // namespace dualcap::master
