#include "edge_support.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "support/paths.hpp"

extern char** environ;

namespace dualcap::edges {
namespace {

std::string read_all(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> environment_with(const std::filesystem::path& tmpdir) {
  std::vector<std::string> env;
  for (char** e = environ; *e != nullptr; ++e) {
    if (std::strncmp(*e, "TMPDIR=", 7) != 0) env.emplace_back(*e);
  }
  env.push_back("TMPDIR=" + tmpdir.string());
  return env;
}

// posix_spawn of dualcap with the given stdout (a file or a pipe's write end).
int spawn(const std::vector<std::string>& arguments, const std::filesystem::path& cwd, const std::filesystem::path& tmpdir,
          const std::filesystem::path& capture, int stdout_fd, bool ignore_sigpipe) {
  std::vector<std::string> words{master::testing::dualcap_executable()};
  words.insert(words.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  auto env = environment_with(tmpdir);
  std::vector<char*> envp;
  for (auto& e : env) envp.push_back(e.data());
  envp.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (stdout_fd >= 0) {
    posix_spawn_file_actions_adddup2(&actions, stdout_fd, 1);
  } else {
    posix_spawn_file_actions_addopen(&actions, 1, (capture / "stdout.txt").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  }
  posix_spawn_file_actions_addopen(&actions, 2, (capture / "stderr.txt").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_addchdir_np(&actions, cwd.c_str());
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  // SIGPIPE as the test wants it; a disposition of SIG_IGN survives exec, a default one is set.
  struct sigaction previous {};
  struct sigaction wanted {};
  wanted.sa_handler = ignore_sigpipe ? SIG_IGN : SIG_DFL;
  sigaction(SIGPIPE, &wanted, &previous);
  pid_t pid = 0;
  const int error = posix_spawn(&pid, argv[0], &actions, &attributes, argv.data(), envp.data());
  sigaction(SIGPIPE, &previous, nullptr);
  posix_spawnattr_destroy(&attributes);
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0) throw std::runtime_error(std::string("cannot start dualcap: ") + std::strerror(error));
  return pid;
}

}  // namespace

Snapshot snapshot(const std::filesystem::path& dir) {
  Snapshot files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) {
    const std::string name = std::filesystem::relative(entry.path(), dir).string();
    if (entry.is_directory()) {
      files[name + "/"] = "";
    } else {
      files[name] = read_all(entry.path());
    }
  }
  return files;
}

std::string differences(const Snapshot& before, const Snapshot& after) {
  std::string text;
  for (const auto& [name, bytes] : before) {
    const auto it = after.find(name);
    if (it == after.end()) {
      text += "  removed: " + name + "\n";
    } else if (it->second != bytes) {
      text += "  changed: " + name + " (" + std::to_string(bytes.size()) + " -> " + std::to_string(it->second.size()) + " bytes)\n";
    }
  }
  for (const auto& [name, bytes] : after) {
    if (!before.contains(name)) text += "  added: " + name + "\n";
  }
  return text;
}

int start(const std::vector<std::string>& arguments, const std::filesystem::path& cwd, const std::filesystem::path& tmpdir,
          const std::filesystem::path& capture) {
  return spawn(arguments, cwd, tmpdir, capture, -1, false);
}

int start_with_pipe(const std::vector<std::string>& arguments, const std::filesystem::path& cwd,
                    const std::filesystem::path& tmpdir, const std::filesystem::path& capture, int& stdout_pipe,
                    bool ignore_sigpipe) {
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error("pipe2 failed");
  const int pid = spawn(arguments, cwd, tmpdir, capture, fds[1], ignore_sigpipe);
  close(fds[1]);
  stdout_pipe = fds[0];
  return pid;
}

Result finish(int pid, const std::filesystem::path& capture) {
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) throw std::runtime_error("waitpid failed");
  Result r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = read_all(capture / "stdout.txt");
  r.err = read_all(capture / "stderr.txt");
  std::filesystem::remove(capture / "stdout.txt");
  std::filesystem::remove(capture / "stderr.txt");
  return r;
}

Result run_dualcap(const std::vector<std::string>& arguments, const std::filesystem::path& cwd,
                   const std::filesystem::path& tmpdir, const std::filesystem::path& capture) {
  return finish(start(arguments, cwd, tmpdir, capture), capture);
}

bool whole_rows(const std::string& csv, std::string& why) {
  if (csv.empty()) return true;
  if (csv.back() != '\n') {
    why = "the last line has no line break (a half row)";
    return false;
  }
  const auto fields = [](std::string_view line) {
    std::size_t count = 1;
    bool quoted = false;
    for (char c : line) {
      if (c == '"') quoted = !quoted;
      if (c == ',' && !quoted) ++count;
    }
    return count;
  };
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  const std::size_t columns = fields(line);
  for (int number = 2; std::getline(in, line); ++number) {
    if (fields(line) != columns) {
      why = "line " + std::to_string(number) + " has " + std::to_string(fields(line)) + " fields, the header " +
            std::to_string(columns);
      return false;
    }
  }
  return true;
}

std::vector<std::string> leftovers(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  if (!std::filesystem::exists(dir)) return names;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.starts_with("dualcap-") || name.find(".part") != std::string::npos) names.push_back(entry.path().string());
  }
  return names;
}

}  // namespace dualcap::edges
