// Runs the dualcap executable as a user would, with its own TMPDIR, and captures its output.
#pragma once

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

namespace dualcap::master::testing {

struct ProcessResult {
  int exit_code = -1;   // the exit status, or 128 + signal number
  std::string out;      // standard output
  std::string err;      // standard error
};

// `tmpdir` becomes TMPDIR of the child (empty: inherited); stdout/stderr go through files in
// `capture_dir`.
ProcessResult run_dualcap(const std::vector<std::string>& arguments, const std::filesystem::path& tmpdir,
                          const std::filesystem::path& capture_dir);

// The same in two halves, to signal the child while it runs.
int start_dualcap(const std::vector<std::string>& arguments, const std::filesystem::path& tmpdir,
                  const std::filesystem::path& capture_dir);
ProcessResult finish_dualcap(int pid, const std::filesystem::path& capture_dir);

// Polls `condition` every 10 ms until it holds (true) or `limit` has passed (false): for what a
// started child is expected to do by itself.
template <class Condition>
bool wait_for(Condition condition, std::chrono::seconds limit = std::chrono::seconds(60)) {
  const auto end = std::chrono::steady_clock::now() + limit;
  while (!condition()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

}  // namespace dualcap::master::testing
