#include "dualcap/sweep/interruption.hpp"

#include <pthread.h>

#include <cerrno>
#include <ctime>

namespace dualcap::sweep {
namespace {

sigset_t interrupt_signals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGHUP);   // the terminal or ssh session went away
  // kill -PIPE reaches the watcher; a write into a closed pipe raises SIGPIPE in the writing
  // thread, where it stays blocked, and the write fails with EPIPE, which the writers check.
  sigaddset(&set, SIGPIPE);
  return set;
}

}  // namespace

InterruptWatcher::InterruptWatcher() {
  const sigset_t set = interrupt_signals();
  pthread_sigmask(SIG_BLOCK, &set, &previous_mask_);
  watcher_ = std::jthread([this](std::stop_token done) { watch(done); });
}

InterruptWatcher::~InterruptWatcher() {
  watcher_.request_stop();
  watcher_.join();
  pthread_sigmask(SIG_SETMASK, &previous_mask_, nullptr);
}

void InterruptWatcher::watch(std::stop_token done) {
  const sigset_t set = interrupt_signals();
  // Woken every 100 ms to see whether the sweep is over; a signal is taken at once.
  const timespec tick{0, 100'000'000};
  while (!done.stop_requested()) {
    const int sig = sigtimedwait(&set, nullptr, &tick);
    if (sig < 0) continue;  // EAGAIN (tick) or EINTR
    if (signal_.load() != 0) {
      // The second signal: end now, the way the signal ends a process.
      pthread_sigmask(SIG_UNBLOCK, &set, nullptr);
      raise(sig);
      continue;
    }
    signal_ = sig;
    stop_.request_stop();
  }
}

}  // namespace dualcap::sweep
