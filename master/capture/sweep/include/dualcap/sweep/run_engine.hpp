// What runs one parameter point: a RunEngine turns a RunSpec into a RunSummary, optionally
// showing every communication point to an observer. Engines are pluggable: the in-process
// libraries (DirectEngine) or the three FMUs through the master (an FMU engine). An engine
// instance is used by one thread at a time; a sweep gives each worker its own.
#pragma once

#include <array>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

#include "dualcap/scenario/run_summary.hpp"
#include "dualcap/scenario/trajectory_point.hpp"
#include "dualcap/sweep/run_spec.hpp"

namespace dualcap::sweep {

using scenario::RunObserver;
using scenario::TrajectoryRow;

class RunEngine {
 public:
  virtual ~RunEngine() = default;
  [[nodiscard]] virtual std::string_view name() const noexcept = 0;
  // Validates the spec (std::invalid_argument naming the field), runs it until its outcome is
  // decided (or to the end time when !spec.options.stop_when_decided) and summarises it by the
  // shared outcome rules. A run that fails throws std::runtime_error with the reason.
  virtual scenario::RunSummary run(const RunSpec& spec, RunObserver* observer = nullptr) = 0;
};

enum class EngineKind {
  direct,  // plant, contact and controller libraries coupled in-process (master/capture/direct)
  fmu,     // the three FMUs through the master's system (the path an external user takes)
};

[[nodiscard]] std::optional<EngineKind> parse_engine_kind(std::string_view text) noexcept;
[[nodiscard]] std::string_view to_string(EngineKind kind) noexcept;

struct EngineOptions {
  std::string system_file;  // fmu: the capture system (.ssp or .ssd); empty: the build's own
  bool strict = false;      // fmu: an input that no connection drives is refused, not warned about
};

// The FMU engine's capture system is not there; the CLI says which flags choose another.
class MissingSystemError : public std::invalid_argument {
 public:
  explicit MissingSystemError(std::filesystem::path file)
      : std::invalid_argument("FMU engine: no capture system at " + file.string() +
                              " (build the target capture_ssp, or name another system file)"),
        file_(std::move(file)) {}
  [[nodiscard]] const std::filesystem::path& file() const noexcept { return file_; }

 private:
  std::filesystem::path file_;
};

// Makes one engine per call (one per sweep worker). Throws MissingSystemError for the FMU
// engine without its system.
using EngineFactory = std::function<std::unique_ptr<RunEngine>()>;
[[nodiscard]] EngineFactory engine_factory(EngineKind kind, const EngineOptions& options = {});

}  // namespace dualcap::sweep
