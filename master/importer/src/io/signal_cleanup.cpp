#include "dualcap/master/io/signal_cleanup.hpp"

#include <dirent.h>
#include <signal.h>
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
#include <thread>

#include "dualcap/master/fmi/call_in_progress.hpp"

namespace dualcap::master {
namespace {

// ---- The signal-time registry (see the header for why it is global). Lock-free atomics only.
enum SlotState : int { kFree = 0, kWriting = 1, kLive = 2, kClaimedByHandler = 3 };

struct Slot {
  std::atomic<int> state{kFree};
  std::array<char, SignalCleanup::kMaxPathLength> path{};
};

std::array<Slot, SignalCleanup::kMaxRegistered> g_slots;  // NOLINT: see the header
// Children to end with the process (SignalTerminatedChild): a pid, 0 free, or kTerminating.
constexpr pid_t kTerminating = -1;
std::array<std::atomic<pid_t>, SignalTerminatedChild::kMaxRegistered> g_children{};  // NOLINT: see the header
std::atomic<const char*> g_crash_advice{nullptr};                                     // NOLINT: see the header

// Signals that end the process on a user's or the system's request: cleaned up, then re-raised.
// SIGHUP: a closed terminal or ssh session; SIGPIPE: a closed reader of standard output;
// SIGQUIT: Ctrl-\ (its default still dumps core afterwards).
constexpr std::array<int, 5> kSignals{SIGINT, SIGTERM, SIGHUP, SIGPIPE, SIGQUIT};
// Faults, in dualcap or in an FMU it called: reported, cleaned up, then left to end the process.
constexpr std::array<int, 5> kFatalSignals{SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT};
std::array<struct sigaction, kSignals.size()> g_previous{};  // written once, before the handler is live
std::array<struct sigaction, kFatalSignals.size()> g_previous_fatal{};
std::once_flag g_install_once;

static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs lock-free atomics");
static_assert(std::atomic<pid_t>::is_always_lock_free, "the signal handler needs lock-free atomics");
static_assert(std::atomic<const char*>::is_always_lock_free, "the signal handler needs lock-free atomics");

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

// Every registered child sent SIGTERM, its slot freed; async-signal-safe. The slot reads
// kTerminating meanwhile, so that its owner does not reap the child (and free the pid for
// another process) before kill(2) is done.
void terminate_registered_children() noexcept {
  for (auto& child : g_children) {
    pid_t pid = child.load();
    if (pid <= 0 || !child.compare_exchange_strong(pid, kTerminating)) continue;
    kill(pid, SIGTERM);
    child.store(0);
  }
}

// Every registered tree removed, every registered child sent SIGTERM; async-signal-safe.
void clean_up_registered() noexcept {
  for (auto& slot : g_slots) {
    int expected = kLive;
    // Claiming the slot keeps its owner from freeing and reusing it while we read the path.
    if (slot.state.compare_exchange_strong(expected, kClaimedByHandler)) {
      remove_tree_at(AT_FDCWD, slot.path.data(), SignalCleanup::kMaxSignalDepth);
    }
  }
  terminate_registered_children();
}

// One line of at most 1 KiB put together on the stack, for write(2): no allocation, no stdio.
class SignalSafeLine {
 public:
  SignalSafeLine& operator<<(const char* text) noexcept {
    for (; text != nullptr && *text != '\0' && size_ < text_.size() - 1; ++text) text_[size_++] = *text;
    return *this;
  }
  SignalSafeLine& operator<<(long number) noexcept {
    char digits[24];
    int count = 0;
    const bool negative = number < 0;
    unsigned long magnitude = negative ? 0UL - static_cast<unsigned long>(number) : static_cast<unsigned long>(number);
    do {
      digits[count++] = static_cast<char>('0' + magnitude % 10);
      magnitude /= 10;
    } while (magnitude != 0);
    if (negative) *this << "-";
    while (count > 0 && size_ < text_.size() - 1) text_[size_++] = digits[--count];
    return *this;
  }
  void write_to_stderr() noexcept {
    text_[size_++] = '\n';
    for (std::size_t done = 0; done < size_;) {
      const ssize_t n = write(STDERR_FILENO, text_.data() + done, size_ - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) return;
      done += static_cast<std::size_t>(n);
    }
  }

 private:
  std::array<char, 1024> text_{};
  std::size_t size_ = 0;
};

const char* fatal_name(int signal_number) noexcept {
  switch (signal_number) {
    case SIGSEGV: return "SIGSEGV";
    case SIGBUS: return "SIGBUS";
    case SIGFPE: return "SIGFPE";
    case SIGILL: return "SIGILL";
    case SIGABRT: return "SIGABRT";
    default: return "a fatal signal";
  }
}

// "SIGSEGV, an invalid memory access": what a fault of that kind means.
const char* describe_fatal(int signal_number) noexcept {
  switch (signal_number) {
    case SIGSEGV: return "SIGSEGV, an invalid memory access";
    case SIGBUS: return "SIGBUS, a bus error";
    case SIGFPE: return "SIGFPE, an arithmetic fault";
    case SIGILL: return "SIGILL, an illegal instruction";
    case SIGABRT: return "SIGABRT, abort()";
    default: return "a fatal signal";
  }
}

// "FMU CrashingContact (instance "contact")".
void name_the_fmu(SignalSafeLine& line, const FmiCall& call) noexcept {
  line << "FMU " << call.fmu->model_identifier << " (instance \"" << call.fmu->instance << "\")";
}

void add_advice(SignalSafeLine& line) noexcept {
  if (const char* advice = g_crash_advice.load(); advice != nullptr) line << "; " << advice;
}

extern "C" void remove_registered_and_reraise(int signal_number) {
  const int saved_errno = errno;
  clean_up_registered();
  for (std::size_t i = 0; i < kSignals.size(); ++i) {
    if (kSignals[i] == signal_number) sigaction(signal_number, &g_previous[i], nullptr);
  }
  errno = saved_errno;
  // Blocked while this handler runs: delivered on return, to the previous disposition.
  raise(signal_number);
}

extern "C" void report_fatal_signal(int signal_number, siginfo_t* info, void*) {
  const int saved_errno = errno;
  const FmiCall call = t_fmi_call;  // this thread's: a fault is delivered to the thread that made it
  const bool sent = info != nullptr && info->si_code <= 0 && info->si_pid != getpid();  // kill(1) from outside
  SignalSafeLine line;
  line << "dualcap: error: ";
  if (sent) {
    line << fatal_name(signal_number) << " sent by process " << static_cast<long>(info->si_pid);
  } else if (call.fmu != nullptr) {
    name_the_fmu(line, call);
    line << " crashed inside " << call.function << " (" << describe_fatal(signal_number) << ")";
  } else {
    line << describe_fatal(signal_number) << ", outside any FMI call (a fault in dualcap itself)";
  }
  line << "; its temporary files are removed";
  if (!sent && call.fmu != nullptr) add_advice(line);
  line.write_to_stderr();
  clean_up_registered();
  for (std::size_t i = 0; i < kFatalSignals.size(); ++i) {
    if (kFatalSignals[i] == signal_number) sigaction(signal_number, &g_previous_fatal[i], nullptr);
  }
  errno = saved_errno;
  // A fault the processor raised comes back when the instruction runs again on return, now to
  // the previous disposition (a core dump with the fault's own state); abort() and kill(2) are
  // raised again, blocked until we return.
  if (info == nullptr || info->si_code <= 0) raise(signal_number);
}

// An exit() or quick_exit() inside an FMI call would end dualcap as if the run had succeeded,
// with its results neither committed nor removed: say so, clean up and end with status 1.
// _exit() from the handler decides the status and skips the handlers and flushes after it.
void report_exit_inside_fmi_call(const char* how, int status, bool with_status) noexcept {
  const FmiCall call = t_fmi_call;  // exit() runs its handlers in the thread that called it
  if (call.fmu == nullptr) return;  // dualcap's own exit
  SignalSafeLine line;
  line << "dualcap: error: ";
  name_the_fmu(line, call);
  line << " called " << how << "(";
  if (with_status) line << static_cast<long>(status);
  line << ") inside " << call.function << ": the run did not finish; its temporary files are removed";
  add_advice(line);
  line.write_to_stderr();
  clean_up_registered();
  _exit(1);
}

extern "C" void on_exit_handler(int status, void*) { report_exit_inside_fmi_call("exit", status, true); }
extern "C" void at_quick_exit_handler() { report_exit_inside_fmi_call("quick_exit", 0, false); }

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
  for (std::size_t i = 0; i < kFatalSignals.size(); ++i) {
    struct sigaction previous {};
    if (sigaction(kFatalSignals[i], nullptr, &previous) != 0) continue;
    if (previous.sa_handler == SIG_IGN) continue;
    g_previous_fatal[i] = previous;
    struct sigaction ours {};
    ours.sa_sigaction = report_fatal_signal;
    sigemptyset(&ours.sa_mask);
    // SA_RESETHAND: a second fault inside the handler ends the process at once.
    ours.sa_flags = SA_SIGINFO | SA_RESETHAND;
    sigaction(kFatalSignals[i], &ours, nullptr);
  }
  on_exit(on_exit_handler, nullptr);
  at_quick_exit(at_quick_exit_handler);
}

}  // namespace

bool SignalCleanup::install() noexcept {
  try {
    std::call_once(g_install_once, install_signal_handlers);
    return true;
  } catch (...) {  // std::system_error from call_once: paths are then removed by RAII only
    return false;
  }
}

void SignalCleanup::set_crash_advice(const char* advice) noexcept { g_crash_advice.store(advice); }

SignalCleanup::SignalCleanup(const std::filesystem::path& path) noexcept {
  if (!install()) return;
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

SignalTerminatedChild::SignalTerminatedChild(pid_t pid) noexcept {
  if (pid <= 0 || !SignalCleanup::install()) return;
  for (std::size_t i = 0; i < g_children.size(); ++i) {
    pid_t expected = 0;
    if (g_children[i].compare_exchange_strong(expected, pid)) {
      slot_ = static_cast<int>(i);
      pid_ = pid;
      return;
    }
  }
}

SignalTerminatedChild::~SignalTerminatedChild() {
  if (slot_ < 0) return;
  auto& child = g_children[static_cast<std::size_t>(slot_)];
  pid_t expected = pid_;
  if (child.compare_exchange_strong(expected, 0)) return;
  // terminate_all() or a handler took the slot: the owner may reap once kill(2) is done.
  while (child.load() == kTerminating) std::this_thread::yield();
}

void SignalTerminatedChild::terminate_all() noexcept { terminate_registered_children(); }

}  // namespace dualcap::master
