#include "dualcap/master/io/signal_cleanup.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <mutex>
#include <string>

namespace dualcap::master {
namespace {

// ---- The signal-time registry (see the header for why it is global). Lock-free atomics only.
enum SlotState : int { kFree = 0, kWriting = 1, kLive = 2, kClaimedByHandler = 3 };

struct Slot {
  std::atomic<int> state{kFree};
  std::array<char, SignalCleanup::kMaxPathLength> path{};
};

std::array<Slot, SignalCleanup::kMaxRegistered> g_slots;  // NOLINT: see the header
// SIGHUP: a closed terminal or ssh session; SIGPIPE: a closed reader of standard output.
constexpr std::array<int, 4> kSignals{SIGINT, SIGTERM, SIGHUP, SIGPIPE};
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

extern "C" void remove_registered_and_reraise(int signal_number) {
  const int saved_errno = errno;
  for (auto& slot : g_slots) {
    int expected = kLive;
    // Claiming the slot keeps its owner from freeing and reusing it while we read the path.
    if (slot.state.compare_exchange_strong(expected, kClaimedByHandler)) {
      remove_tree_at(AT_FDCWD, slot.path.data(), SignalCleanup::kMaxSignalDepth);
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
    ours.sa_handler = remove_registered_and_reraise;
    sigemptyset(&ours.sa_mask);
    ours.sa_flags = 0;
    sigaction(kSignals[i], &ours, nullptr);
  }
}

}  // namespace

SignalCleanup::SignalCleanup(const std::filesystem::path& path) noexcept {
  try {
    std::call_once(g_install_once, install_signal_handlers);
  } catch (...) {  // std::system_error from call_once: the path then is removed by RAII only
    return;
  }
  const std::string& text = path.native();
  if (text.size() >= kMaxPathLength) return;
  for (std::size_t i = 0; i < g_slots.size(); ++i) {
    int expected = kFree;
    if (g_slots[i].state.compare_exchange_strong(expected, kWriting)) {
      std::memcpy(g_slots[i].path.data(), text.c_str(), text.size() + 1);
      g_slots[i].state.store(kLive, std::memory_order_release);
      slot_ = static_cast<int>(i);
      return;
    }
  }
}

SignalCleanup::~SignalCleanup() {
  if (slot_ < 0) return;
  int expected = kLive;
  // Fails only when the handler has claimed the slot; the process is ending then anyway.
  g_slots[static_cast<std::size_t>(slot_)].state.compare_exchange_strong(expected, kFree);
}

}  // namespace dualcap::master
