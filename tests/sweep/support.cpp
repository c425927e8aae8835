#include "support.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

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

SweepSettings small_sweep(const std::filesystem::path& out, unsigned jobs, const std::string& grid) {
  SweepSettings s;
  s.out_dir = out;
  // The earlier capture rule at Table 2's midpoint: the small grid's runs decide within 0.3 s
  // (V_h = 0.25 captures at the first touch of both hands, 0.18 s), which keeps the sweep tests fast.
  s.base.options.rules.end_time = kSmallEndTime;
  s.base.scenario.control.grasp.rule = controller::CaptureRule::simultaneous_touch;
  s.base.scenario.initial.target_offset = Vec2::Zero();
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

}  // namespace dualcap::sweep::support
