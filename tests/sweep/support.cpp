#include "support.hpp"

#include "dualcap/sweep/parameter_table.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "dualcap/sweep/design.hpp"

extern char** environ;

namespace dualcap::sweep::support {

ScratchDir::ScratchDir(const std::string& label) {
  const char* tmp = std::getenv("TMPDIR");
  std::string pattern = std::string(tmp != nullptr && *tmp != '\0' ? tmp : "/tmp") + "/dualcap-" + label + "-XXXXXX";
  if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed for " + pattern);
  path_ = pattern;
}

ScratchDir::~ScratchDir() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_text(const std::filesystem::path& file, const std::string& text) {
  std::ofstream(file, std::ios::binary | std::ios::trunc) << text;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (char ch : line) {
    if (ch == '"') {
      quoted = !quoted;
    } else if (ch == ',' && !quoted) {
      out.emplace_back();
    } else {
      out.back() += ch;
    }
  }
  return out;
}

std::string without_wall_time(const std::string& table) {
  std::string out;
  for (const std::string& line : lines_of(table)) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

void set(RunSpec& spec, std::string_view name, double value) { parameter_table().at(name).set(spec, value); }

direct::Setup scenario_of(const RunSpec& spec) {
  return direct::Setup::of(spec.settings, spec.communication_step, spec.contact_step);
}

SweepSettings small_sweep(const std::filesystem::path& out, unsigned jobs, const std::string& grid) {
  SweepSettings s;
  s.out_dir = out;
  // The earlier capture rule at Table 2's midpoint: the small grid's runs decide within 0.3 s
  // (V_h = 0.25 captures at the first touch of both hands, 0.18 s), which keeps the sweep tests fast.
  s.base.options.rules.end_time = kSmallEndTime;
  set(s.base, "controller.capture.rule", 0);  // simultaneous touch
  set(s.base, "plant.init.target.dx", 0.0);
  s.assignments = {"run.end_time=0.3", "controller.capture.rule=0", "plant.init.target.dx=0"};
  s.design = std::make_shared<GridDesign>(parse_grid(grid, "small.grid"));
  s.engine = engine_factory(EngineKind::direct);
  s.jobs = jobs;
  s.progress = ProgressMode::none;
  return s;
}

ProcessResult run_process(const std::string& program, const std::vector<std::string>& arguments,
                          const std::filesystem::path& cwd, const std::map<std::string, std::string>& environment) {
  const std::filesystem::path out_file = cwd / ".stdout", err_file = cwd / ".stderr";
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addchdir_np(&actions, cwd.c_str());
  std::vector<std::string> words{program};
  words.insert(words.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  std::vector<std::string> env_text;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string entry = *e;
    if (!environment.contains(entry.substr(0, entry.find('=')))) env_text.push_back(entry);
  }
  for (const auto& [name, value] : environment) env_text.push_back(name + "=" + value);
  std::vector<char*> envp;
  for (std::string& e : env_text) envp.push_back(e.data());
  envp.push_back(nullptr);
  pid_t pid = 0;
  const int error = posix_spawn(&pid, program.c_str(), &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0) throw std::runtime_error("cannot start " + program);
  int status = 0;
  waitpid(pid, &status, 0);
  ProcessResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = read_text(out_file);
  r.err = read_text(err_file);
  std::filesystem::remove(out_file);
  std::filesystem::remove(err_file);
  return r;
}

bool python_has_matplotlib() {
  if (access("/usr/bin/python3", X_OK) != 0) return false;
  ScratchDir dir("python");
  return run_process("/usr/bin/python3", {"-c", "import matplotlib"}, dir.path()).exit_code == 0;
}

namespace {

std::string csv_line(const std::vector<std::string>& fields) {
  std::string line;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i > 0) line += ',';
    if (fields[i].find_first_of(",\"") == std::string::npos) {
      line += fields[i];
      continue;
    }
    line += '"';
    for (char c : fields[i]) line += c == '"' ? std::string("\"\"") : std::string(1, c);
    line += '"';
  }
  return line;
}

// Line `i` of the table (0: the header) whose run id is `run`.
std::size_t line_of(const std::vector<std::string>& lines, std::size_t run) {
  for (std::size_t i = 1; i < lines.size(); ++i) {
    if (csv_fields(lines[i])[0] == std::to_string(run)) return i;
  }
  throw std::runtime_error("no run " + std::to_string(run) + " in the table");
}

std::string joined(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += line + "\n";
  return text;
}

}  // namespace

std::string with_field(const std::string& table, std::size_t run, const std::string& column, const std::string& value) {
  std::vector<std::string> lines = lines_of(table);
  const std::vector<std::string> header = csv_fields(lines[0]);
  const auto at = std::find(header.begin(), header.end(), column);
  if (at == header.end()) throw std::runtime_error("no column " + column);
  const std::size_t i = line_of(lines, run);
  std::vector<std::string> fields = csv_fields(lines[i]);
  fields[static_cast<std::size_t>(at - header.begin())] = value;
  lines[i] = csv_line(fields);
  return joined(lines);
}

std::vector<BadRow> bad_rows() {
  const auto field = [](std::size_t run, std::string column, std::string value) {
    return [=](const std::string& table) { return with_field(table, run, column, value); };
  };
  const auto capture = "run 3: ";
  std::vector<BadRow> rows{
      {"UnknownOutcome", 3, field(3, "outcome", "banana"), std::string(capture) + "outcome: \"banana\" is not capture, base_collision or escape"},
      {"ReasonOfAnotherOutcome", 3, field(3, "reason_kind", "base_touched"),
       std::string(capture) + "reason_kind: \"base_touched\" is not a reason for capture (grasp_held or simultaneous_touch)"},
      {"UnknownReason", 3, field(3, "reason_kind", "held"), std::string(capture) + "reason_kind: \"held\" is not a reason for capture"},
      {"ChangedSpeedRatio", 3, field(3, "controller.control.speed_ratio", "9"),
       std::string(capture) + "controller.control.speed_ratio: 9, this sweep's design has 7"},
      {"FailedWithAnOutcome", 3, field(3, "status", "failed"),
       std::string(capture) + "outcome: \"capture\" with status failed: a failed run has no result"},
      {"NaNInANumber", 3, field(3, "final_target_omega", "nan"), std::string(capture) + "final_target_omega: \"nan\" is not a finite number"},
      {"InfInATime", 3, field(3, "end_time", "inf"), std::string(capture) + "end_time: \"inf\" is not a finite number"},
      {"UnknownStatus", 3, field(3, "status", "done"), std::string(capture) + "status: \"done\" is neither ok nor failed"},
      {"CaptureTimeOfAnEscape", 2, field(2, "capture_time", "0.3"), "run 2: capture_time: \"0.3\": only a capture has one (outcome escape)"},
      {"ArmOfAReasonWithoutOne", 3, field(3, "arm", "1"), std::string(capture) + "arm: \"1\": "},
      {"NoArmOfAnArmReason", 3,
       [](const std::string& table) { return with_field(with_field(table, 3, "outcome", "escape"), 3, "reason_kind", "arm_singular"); },
       std::string(capture) + "arm: \"0\": arm_singular names arm 1 or 2"},
      {"NegativeImpacts", 3, field(3, "impacts1", "-1"), std::string(capture) + "impacts1: \"-1\" is not a whole number >= 0"},
      {"ErrorOfAFinishedRun", 3, field(3, "error", "boom"), std::string(capture) + "error: \"boom\": a run with status ok has no error"},
      {"RunTwice", 3,
       [](const std::string& table) {
         std::vector<std::string> lines = lines_of(table);
         lines.push_back(lines[line_of(lines, 3)]);
         return joined(lines);
       },
       std::string(capture) + "run_id: also on line"},
      {"CutLastRow", 0,
       [](const std::string& table) {
         const std::string whole = table.substr(0, table.size() - 1);
         return whole.substr(0, whole.rfind('\n') + 1 + 12);
       },
       "row: cut short", true},
  };
  return rows;
}

void PrintTo(const BadRow& row, std::ostream* os) { *os << row.name; }

std::map<std::string, std::string> snapshot(const std::filesystem::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) {
    if (entry.is_regular_file()) files[entry.path().lexically_relative(dir).string()] = read_text(entry.path());
  }
  return files;
}

}  // namespace dualcap::sweep::support
