// dualcap sweep-child (internal, not listed): one run of a sweep, for `dualcap sweep --isolate`.
// Reads the design as its parent did (the same flags), runs run ID and writes its sweep.csv row
// on file descriptor 3 (sweep/isolation.hpp). Exit 0 with a row, also when the run failed;
// kChildSetupFailure with the reason on stderr when the design or the engine cannot be made.
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdio>
#include <exception>
#include <memory>
#include <string>

#include "arguments.hpp"
#include "sweep_design_flags.hpp"
#include "dualcap/sweep/isolation.hpp"
#include "dualcap/sweep/sweep_table.hpp"

namespace dualcap::cli {
namespace {

constexpr std::array kSweepChildFlags{
    kGridFlag, kSweepSetFlag, kMonteCarloFlag, kPerCellFlag, kSeedFlag, kDistFlag, kEngineFlag, kSystemFlag, kStrictFlag,
    Flag{"--parent-pid", "PID", Arity::One, "the sweep that started this child (it dies with it)"},
};

constexpr CommandSyntax kSweepChildSyntax{
    "sweep-child", "ID", 1, 1,
    "Internal: runs run ID of a sweep for `dualcap sweep --isolate` and writes its sweep.csv row\n"
    "on file descriptor 3.",
    kSweepChildFlags};

bool write_all(int fd, const std::string& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

}  // namespace

int sweep_child_main(std::span<const std::string_view> words) {
  const Arguments args = parse_arguments(kSweepChildSyntax, words);
  if (args.help()) {
    std::fputs(help_text(kSweepChildSyntax).c_str(), stdout);
    return 0;
  }
  if (const auto parent = args.whole_number("--parent-pid")) {
    if (!sweep::bind_child_to_parent(static_cast<long>(*parent))) return 1;  // the sweep is gone
  }
  sweep::SweepSettings settings;
  std::unique_ptr<sweep::RunEngine> engine;
  std::size_t id = 0;
  try {
    read_sweep_design(args, settings);
    const auto parsed = std::stoull(args.operands().front());
    if (parsed >= settings.design->size()) throw UsageError("run id " + args.operands().front() + " is not in the design");
    id = static_cast<std::size_t>(parsed);
    engine = settings.engine();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return sweep::kChildSetupFailure;
  }
  const sweep::RunRecord record = sweep::run_point(*engine, settings, id);
  return write_all(sweep::kChildResultFd, sweep::format_row(record) + "\n") ? 0 : 1;
}

}  // namespace dualcap::cli
