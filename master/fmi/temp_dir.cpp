#include "dualcap/master/fmi/temp_dir.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace dualcap::master {
namespace {

// ---- The signal-time registry: the one piece of process-wide mutable state of the master,
// because a signal handler can reach nothing else. Lock-free atomics only.
enum SlotState : int { kFree = 0, kWriting = 1, kLive = 2, kClaimedByHandler = 3 };

struct Slot {
  std::atomic<int> state{kFree};
  std::array<char, TempDir::kMaxPathLength> path{};
};

std::array<Slot, TempDir::kMaxRegistered> g_slots;  // NOLINT: see above
constexpr std::array<int, 2> kSignals{SIGINT, SIGTERM};
std::array<struct sigaction, kSignals.size()> g_previous{};  // written once, before the handler is live
std::once_flag g_install_once;

static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs lock-free atomics");

// Removes the tree `name` under directory `parent`; async-signal-safe (raw syscalls, stack
// buffers, bounded depth).
void remove_tree_at(int parent, const char* name, int depth) noexcept {
  if (unlinkat(parent, name, 0) == 0 || errno == ENOENT) return;
  if (depth <= 0) return;
  const int dir = openat(parent, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (dir < 0) return;
  // Entries removed while reading may make getdents skip others: read again until a pass finds
  // nothing left (bounded, so a directory that keeps refilling cannot hold the handler).
  for (int pass = 0; pass < 4; ++pass) {
    bool found = false;
    alignas(8) char buffer[2048];
    lseek(dir, 0, SEEK_SET);
    for (;;) {
      const long n = syscall(SYS_getdents64, dir, buffer, sizeof buffer);
      if (n <= 0) break;
      for (long offset = 0; offset < n;) {
        // Layout of struct linux_dirent64, which glibc's struct dirent64 mirrors.
        unsigned short length = 0;
        std::memcpy(&length, buffer + offset + offsetof(struct dirent64, d_reclen), sizeof length);
        const char* entry = buffer + offset + offsetof(struct dirent64, d_name);
        offset += length;
        if (entry[0] == '.' && (entry[1] == '\0' || (entry[1] == '.' && entry[2] == '\0'))) continue;
        found = true;
        remove_tree_at(dir, entry, depth - 1);
      }
    }
    if (!found) break;
  }
  close(dir);
  unlinkat(parent, name, AT_REMOVEDIR);
}

extern "C" void remove_temp_dirs_and_reraise(int signal_number) {
  const int saved_errno = errno;
  for (auto& slot : g_slots) {
    int expected = kLive;
    // Claiming the slot keeps its owner from freeing and reusing it while we read the path.
    if (slot.state.compare_exchange_strong(expected, kClaimedByHandler)) {
      remove_tree_at(AT_FDCWD, slot.path.data(), TempDir::kMaxSignalDepth);
    }
  }
  for (std::size_t i = 0; i < kSignals.size(); ++i) {
    if (kSignals[i] == signal_number) sigaction(signal_number, &g_previous[i], nullptr);
  }
  errno = saved_errno;
  // Blocked while this handler runs: delivered on return, to the previous disposition.
  raise(signal_number);
}

void install_signal_handlers() {
  for (std::size_t i = 0; i < kSignals.size(); ++i) {
    struct sigaction previous {};
    if (sigaction(kSignals[i], nullptr, &previous) != 0) continue;
    if (previous.sa_handler == SIG_IGN) continue;  // the application chose to ignore it
    g_previous[i] = previous;
    struct sigaction ours {};
    ours.sa_handler = remove_temp_dirs_and_reraise;
    sigemptyset(&ours.sa_mask);
    ours.sa_flags = 0;
    sigaction(kSignals[i], &ours, nullptr);
  }
}

int register_path(const std::string& path) noexcept {
  if (path.size() >= TempDir::kMaxPathLength) return -1;
  for (std::size_t i = 0; i < g_slots.size(); ++i) {
    int expected = kFree;
    if (g_slots[i].state.compare_exchange_strong(expected, kWriting)) {
      std::memcpy(g_slots[i].path.data(), path.c_str(), path.size() + 1);
      g_slots[i].state.store(kLive, std::memory_order_release);
      return static_cast<int>(i);
    }
  }
  return -1;
}

void unregister_path(int slot) noexcept {
  if (slot < 0) return;
  int expected = kLive;
  // Fails only when the handler has claimed the slot; the process is ending then anyway.
  g_slots[static_cast<std::size_t>(slot)].state.compare_exchange_strong(expected, kFree);
}

std::filesystem::path default_parent() {
  const char* tmpdir = std::getenv("TMPDIR");
  return (tmpdir != nullptr && *tmpdir != '\0') ? std::filesystem::path(tmpdir) : "/tmp";
}

}  // namespace

TempDir::TempDir(std::string_view prefix, const std::filesystem::path& parent) {
  std::call_once(g_install_once, install_signal_handlers);
  // Absolute before mkdtemp, so nothing after it can throw and leak the directory.
  const std::filesystem::path base = std::filesystem::absolute(parent.empty() ? default_parent() : parent);
  std::string pattern = (base / std::string(prefix)).string() + "XXXXXX";
  std::vector<char> buffer(pattern.begin(), pattern.end());
  buffer.push_back('\0');
  if (mkdtemp(buffer.data()) == nullptr) {
    const int error = errno;
    throw std::runtime_error("cannot create a temporary directory in " + base.string() + ": " +
                             std::generic_category().message(error));
  }
  path_ = std::filesystem::path(buffer.data());
  slot_ = register_path(path_.string());
}

TempDir::~TempDir() {
  // Remove first, unregister after: a signal in between finds the tree still registered.
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
  unregister_path(slot_);
}

}  // namespace dualcap::master
