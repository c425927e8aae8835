// Which FMI call this thread is inside, for the report of an FMU that ends the process: one that
// calls exit() or quick_exit(), or crashes (SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT) while
// dualcap waits for it to return. The exit and fatal-signal handlers of io/signal_cleanup read
// it (see there), and must find it with plain loads, without allocating or locking.
//
// The record is a thread_local pair of pointers, the second of the two pieces of process-wide
// mutable state of the master (the first is SignalCleanup's registry): a handler can reach
// nothing else. It costs two stores around every FMI call (Instance sets it through
// FmiCallScope), no allocation: `fmu` points to strings the Instance owns for its lifetime, and
// `function` to a string literal. Thread-local, so that a sweep's worker sees only its own call,
// and a crash in one thread is not blamed on an FMU another thread is stepping: synchronous
// signals (SIGSEGV, abort()'s SIGABRT) and exit() run their handlers in the thread that caused
// them.
#pragma once

namespace dualcap::master {

// An instance as the report names it: NUL-terminated, valid while the instance lives.
struct FmuIdentity {
  const char* instance = "";
  const char* model_identifier = "";
};

struct FmiCall {
  const FmuIdentity* fmu = nullptr;  // nullptr: no FMI call is running in this thread
  const char* function = nullptr;    // "fmi2DoStep", ...
};

// constinit and trivial: read without a TLS initialisation wrapper, so also from a signal
// handler of the thread.
extern constinit thread_local FmiCall t_fmi_call;

// Marks the lifetime of one FMI call in this thread (the previous record back afterwards).
class FmiCallScope {
 public:
  FmiCallScope(const FmuIdentity& fmu, const char* function) noexcept : previous_(t_fmi_call) {
    t_fmi_call = {&fmu, function};
  }
  ~FmiCallScope() { t_fmi_call = previous_; }
  FmiCallScope(const FmiCallScope&) = delete;
  FmiCallScope& operator=(const FmiCallScope&) = delete;

 private:
  FmiCall previous_;
};

}  // namespace dualcap::master
