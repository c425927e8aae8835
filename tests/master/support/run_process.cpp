#include "support/run_process.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cstring>
#include <stdexcept>

#include "support/paths.hpp"
#include "support/scratch_dir.hpp"

extern char** environ;

namespace dualcap::master::testing {

int start_dualcap(const std::vector<std::string>& arguments, const std::filesystem::path& tmpdir,
                  const std::filesystem::path& capture_dir) {
  std::vector<std::string> words{dualcap_executable()};
  words.insert(words.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (auto& word : words) argv.push_back(word.data());
  argv.push_back(nullptr);

  std::vector<std::string> environment;
  for (char** e = environ; *e != nullptr; ++e) {
    if (std::strncmp(*e, "TMPDIR=", 7) != 0 || tmpdir.empty()) environment.emplace_back(*e);
  }
  if (!tmpdir.empty()) environment.push_back("TMPDIR=" + tmpdir.string());
  std::vector<char*> envp;
  for (auto& entry : environment) envp.push_back(entry.data());
  envp.push_back(nullptr);

  const auto out_file = capture_dir / "stdout.txt";
  const auto err_file = capture_dir / "stderr.txt";
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_addopen(&actions, 2, err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) throw std::runtime_error(std::string("cannot start ") + argv[0] + ": " + std::strerror(spawned));
  return pid;
}

ProcessResult finish_dualcap(int pid, const std::filesystem::path& capture_dir) {
  const auto out_file = capture_dir / "stdout.txt";
  const auto err_file = capture_dir / "stderr.txt";
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) throw std::runtime_error("waitpid failed");
  ProcessResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  result.out = read_text(out_file);
  result.err = read_text(err_file);
  std::filesystem::remove(out_file);
  std::filesystem::remove(err_file);
  return result;
}

ProcessResult run_dualcap(const std::vector<std::string>& arguments, const std::filesystem::path& tmpdir,
                          const std::filesystem::path& capture_dir) {
  return finish_dualcap(start_dualcap(arguments, tmpdir, capture_dir), capture_dir);
}

}  // namespace dualcap::master::testing
