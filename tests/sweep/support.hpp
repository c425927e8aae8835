// Helpers of the sweep tests: scratch directories, files as text, small sweeps, processes.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "dualcap/sweep/sweep_runner.hpp"

namespace dualcap::sweep::support {

// A fresh directory under $TMPDIR (or /tmp), removed with everything in it at the end.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& label);
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  [[nodiscard]] const std::filesystem::path& path() const noexcept { return path_; }
  [[nodiscard]] std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

std::string read_text(const std::filesystem::path& file);
void write_text(const std::filesystem::path& file, const std::string& text);
std::vector<std::string> lines_of(const std::string& text);
// One CSV line's fields, quotes removed (fields with commas are quoted).
std::vector<std::string> csv_fields(const std::string& line);
// The table without its last column (wall_time): what must not depend on jobs, shards or resumes.
std::string without_wall_time(const std::string& table);

// The small grid of the tests: 2 x 2 x 2 of the paper's triple, end_time 0.3 s so that V_h = 0.1
// times out (first contact at 0.45 s) while V_h = 0.25 captures (0.18 s).
constexpr const char* kSmallGrid =
    "# theta_h x K_h x V_h\n"
    "controller.control.tracking_angle = 65, 80\n"
    "controller.control.speed_ratio = 1:7:6\n"
    "V_h = 0.1, 0.25   # m/s\n";
constexpr double kSmallEndTime = 0.3;

SweepSettings small_sweep(const std::filesystem::path& out, unsigned jobs, const std::string& grid = kSmallGrid);

struct ProcessResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};
// Runs `program arguments...` in `cwd` with extra environment variables, waits, captures output.
ProcessResult run_process(const std::string& program, const std::vector<std::string>& arguments,
                          const std::filesystem::path& cwd, const std::map<std::string, std::string>& environment = {});

bool python_has_matplotlib();

}  // namespace dualcap::sweep::support
