// Helpers of the sweep tests: scratch directories, files as text, small sweeps, processes.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "dualcap/direct/setup.hpp"
#include "dualcap/sweep/sweep_runner.hpp"

namespace dualcap::sweep::support {

// The spec's parameter NAME set through the parameter table (with its mirrors and checks).
void set(RunSpec& spec, std::string_view name, double value);
// The libraries' structs the in-process engine runs `spec` with.
[[nodiscard]] direct::Setup scenario_of(const RunSpec& spec);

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

// A sweep.csv with one row that no sweep writes (as a person or a tool might leave it), and the
// words of the refusal every reader (merge, --resume, the reproduction's report) gives it.
struct BadRow {
  std::string name;
  std::size_t run = 0;  // the run whose row is bad (the last row's for a cut one)
  std::function<std::string(const std::string& table)> edit;
  std::string message;
  bool resume_reruns = false;  // a cut last row: --resume's repair, which reruns it
};
void PrintTo(const BadRow& row, std::ostream* os);  // its name, in gtest's messages
// One of each class, on the small sweep's rows (run 3 a capture, run 2 an escape).
std::vector<BadRow> bad_rows();
// The table with field `column` of run `run` set to `value` (the row rewritten as CSV).
std::string with_field(const std::string& table, std::size_t run, const std::string& column, const std::string& value);
// Every file under `dir` with its content: what a refusal must leave as it was.
std::map<std::string, std::string> snapshot(const std::filesystem::path& dir);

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
