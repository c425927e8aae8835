// Helpers of the issue-15 tests ("reliability at the edges of a run"): `dualcap` run in a
// scratch folder with its own TMPDIR, snapshots of folders to compare byte for byte, a child
// whose standard output is a pipe the test can close, and checks of CSV rows.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace dualcap::edges {

struct Result {
  int exit_code = -1;  // exit status, or 128 + the signal
  std::string out, err;
};

// Every regular file under `dir` (relative path -> bytes); folders as "<path>/".
using Snapshot = std::map<std::string, std::string>;
[[nodiscard]] Snapshot snapshot(const std::filesystem::path& dir);
// What differs between two snapshots, one line per path, for failure messages.
[[nodiscard]] std::string differences(const Snapshot& before, const Snapshot& after);

// `dualcap arguments...` in `cwd` with TMPDIR=`tmpdir`; stdout and stderr captured through files
// in `capture` (not in cwd, so that a snapshot of cwd sees only what dualcap wrote).
Result run_dualcap(const std::vector<std::string>& arguments, const std::filesystem::path& cwd,
                   const std::filesystem::path& tmpdir, const std::filesystem::path& capture);

// The same, started and not waited for; stdout is the write end of a pipe whose read end is
// returned in `stdout_pipe` (stderr goes to `capture`/stderr.txt). `ignore_sigpipe`: the child
// starts with SIGPIPE ignored (as under some shells and Python), so it sees EPIPE instead.
int start_with_pipe(const std::vector<std::string>& arguments, const std::filesystem::path& cwd,
                    const std::filesystem::path& tmpdir, const std::filesystem::path& capture, int& stdout_pipe,
                    bool ignore_sigpipe = false);
// Started with stdout and stderr into files in `capture`.
int start(const std::vector<std::string>& arguments, const std::filesystem::path& cwd, const std::filesystem::path& tmpdir,
          const std::filesystem::path& capture);
Result finish(int pid, const std::filesystem::path& capture);

// A CSV whose every line is a whole row: it ends with a line break and every line has the
// header's number of fields. Empty: true. The reason when false goes to `why`.
[[nodiscard]] bool whole_rows(const std::string& csv, std::string& why);

// Names under `dir` that the master leaves only when it fails to clean up.
[[nodiscard]] std::vector<std::string> leftovers(const std::filesystem::path& dir);

}  // namespace dualcap::edges
