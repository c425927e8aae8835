// `dualcap sweep --isolate`: each run in a child process, so that a third-party FMU that
// segfaults or aborts fails only its own run.
//
// The parent spawns (posix_spawn: the sweep is multi-threaded) `child_command` + the run id.
// The child (the hidden subcommand `dualcap sweep-child`) makes the engine, runs that one id
// and writes its sweep.csv row on file descriptor 3; its stdout and stderr go to the parent's
// stderr, each line prefixed with "run ID: ". Every child gets a private TMPDIR (where the FMU
// importer unpacks) that the parent removes however the child ends, also after SIGKILL. The
// children run in their own process group (a terminal's Ctrl-C reaches only the parent, which
// then kills them) and die with the parent (PR_SET_PDEATHSIG), so none is left orphaned.
#pragma once

#include <cstddef>
#include <optional>
#include <stop_token>
#include <string>
#include <vector>

namespace dualcap::sweep {

struct IsolationSettings {
  std::vector<std::string> child_command;  // argv of the child without the run id (argv[0]: a path)
  std::optional<double> timeout_seconds;   // a child running longer is killed; its run fails
};

// How one child ended.
struct ChildOutcome {
  enum class Kind {
    row,          // a sweep.csv row (`text`): the run finished, ok or failed by the engine
    crashed,      // killed by a signal, timed out, or no valid row: `text` says why
    setup_error,  // the child could not make the engine (bad --system...): `text`; stops the sweep
    interrupted,  // the sweep was stopped while the child ran: nothing to record
  };
  Kind kind = Kind::crashed;
  std::string text;
};

// The child's exit status when it cannot make its engine (the parent then stops the sweep
// with the child's message, as a worker thread does when its engine cannot be made).
inline constexpr int kChildSetupFailure = 3;
// The file descriptor the child writes its row to.
inline constexpr int kChildResultFd = 3;

// Runs run `id` in a child. `fields` is the number of sweep.csv columns (a row with another
// count is refused as "no valid row"). A stop request kills the running child (SIGKILL).
// std::runtime_error when no child can be started (the sweep cannot go on).
[[nodiscard]] ChildOutcome run_in_child(const IsolationSettings& settings, std::size_t id, std::size_t fields,
                                        std::stop_token stop);

// The child's side, called first by `dualcap sweep-child`: dies with its parent (PR_SET_PDEATHSIG)
// and returns false when that parent (pid `parent`) is already gone.
bool bind_child_to_parent(long parent);

// "killed by signal 11 (SIGSEGV)" / "exited with status 1": words for a wait() status.
[[nodiscard]] std::string describe_wait_status(int status);

}  // namespace dualcap::sweep
