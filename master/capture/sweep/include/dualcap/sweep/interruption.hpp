// SIGINT, SIGTERM, SIGHUP and SIGPIPE turned into a stop request, so that an interrupted sweep ends in order:
// no new run starts, its engines (and the FMUs they unpacked) are destroyed, --isolate's
// children are killed and their temporary directories removed, sweep.csv keeps every
// finished run (--resume continues).
//
// The constructor blocks the four signals in the calling thread, so every thread it starts
// afterwards (the sweep's workers) has them blocked too, and one watcher thread takes them with
// sigtimedwait(). A second signal is not waited for: it is raised again with the signals
// unblocked in the watcher, so the process ends at once (TempDir's handler still removes the
// unpacked FMUs). Make it before any other thread, in the thread that runs the sweep.
#pragma once

#include <atomic>
#include <signal.h>
#include <stop_token>
#include <thread>

namespace dualcap::sweep {

class InterruptWatcher {
 public:
  InterruptWatcher();
  ~InterruptWatcher();  // stops the watcher; restores the calling thread's signal mask
  InterruptWatcher(const InterruptWatcher&) = delete;
  InterruptWatcher& operator=(const InterruptWatcher&) = delete;

  [[nodiscard]] std::stop_token token() const noexcept { return stop_.get_token(); }
  // The signal that requested the stop, 0 when none did.
  [[nodiscard]] int signal() const noexcept { return signal_.load(); }

 private:
  void watch(std::stop_token done);

  std::stop_source stop_;
  std::atomic<int> signal_{0};
  sigset_t previous_mask_{};
  std::jthread watcher_;  // last: started after everything it uses
};

}  // namespace dualcap::sweep
