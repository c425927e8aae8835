#include "dualcap/master/observer/csv_writer.hpp"

#include <pthread.h>
#include <signal.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <string_view>
#include <system_error>
#include <thread>

namespace dualcap::master {
namespace {

// Every signal but the faults: a signal sent to the process is then taken by the run's thread,
// as it was before there was a writer thread (a command may take its signals there, or wait
// for them on a thread of its own). A fault cannot be blocked usefully: it is delivered to the
// thread that makes it. SIGXFSZ is blocked too: a file past the size limit (RLIMIT_FSIZE) then
// fails its write with EFBIG, which ends the run with a message, the temporary removed.
sigset_t signals_the_writer_blocks() {
  sigset_t set;
  sigfillset(&set);
  for (const int fault : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT, SIGTRAP, SIGSYS}) sigdelset(&set, fault);
  return set;
}

}  // namespace

// The writer thread and the blocks it shares with the run. The run fills blocks in a fixed
// cycle and the writer formats them in the same cycle, so one count (blocks handed over and not
// yet written) says which block is whose: the run may fill the next one while fewer than
// kBlocks are queued. The mutex and the count hand each block over with its contents; the
// formatting itself runs outside the lock.
class CsvWriter::WriterThread {
 public:
  WriterThread(TextOut& out, std::span<const unsigned char> is_string, std::size_t capacity)
      : out_(out), is_string_(is_string) {
    const std::size_t width = 1 + is_string.size();
    const auto strings = static_cast<std::size_t>(std::count(is_string.begin(), is_string.end(), 1));
    for (RowBlock& block : blocks_) {
      block.capacity = capacity;
      block.values.resize(capacity * width);
      block.text_ends.reserve(capacity * strings);
    }
    // Started with the signals blocked, so that none is delivered to it from its first
    // instruction on (it inherits the mask); the run's thread then gets its own mask back.
    const sigset_t blocked = signals_the_writer_blocks();
    sigset_t previous;
    pthread_sigmask(SIG_BLOCK, &blocked, &previous);
    try {
      thread_ = std::thread([this] { write(); });
    } catch (...) {
      pthread_sigmask(SIG_SETMASK, &previous, nullptr);
      throw;
    }
    pthread_sigmask(SIG_SETMASK, &previous, nullptr);
    // Named for top -H, gdb and the tests (at most 15 characters).
    pthread_setname_np(thread_.native_handle(), kThreadName);
  }

  // Without finish(): the rows not yet written are dropped (the block being written is
  // finished first; the file is not committed anyway).
  ~WriterThread() {
    {
      const std::lock_guard lock(mutex_);
      ending_ = true;
      abandoned_ = true;
    }
    filled_.notify_one();
    if (thread_.joinable()) thread_.join();
  }
  WriterThread(const WriterThread&) = delete;
  WriterThread& operator=(const WriterThread&) = delete;

  // The block the run fills now.
  [[nodiscard]] RowBlock& filling() noexcept { return blocks_[filling_]; }

  // Throws the writer's first error, if it had one.
  void check() const {
    if (failed_.load(std::memory_order_acquire)) std::rethrow_exception(error_);
  }

  // The full block to the writer; waits until the next one is free (or the writer failed:
  // then throws its error).
  void hand_over() {
    {
      const std::lock_guard lock(mutex_);
      ++queued_;
    }
    filled_.notify_one();
    filling_ = (filling_ + 1) % kBlocks;
    {
      std::unique_lock lock(mutex_);
      free_.wait(lock, [this] { return queued_ < kBlocks || failed_.load(std::memory_order_relaxed); });
    }
    check();
    blocks_[filling_].clear();
  }

  // The rows of the block being filled too, then waits for the writer to end; throws its error.
  // The TextOut is the caller's again afterwards (its last partial block not yet written).
  void finish() {
    if (thread_.joinable()) {
      {
        const std::lock_guard lock(mutex_);
        if (blocks_[filling_].rows > 0) ++queued_;
        ending_ = true;
      }
      filled_.notify_one();
      thread_.join();
    }
    check();
  }

 private:
  void write() noexcept {
    for (std::size_t next = 0;; next = (next + 1) % kBlocks) {
      {
        std::unique_lock lock(mutex_);
        filled_.wait(lock, [this] { return queued_ > 0 || ending_; });
        if (abandoned_ || queued_ == 0) return;
      }
      try {
        format_rows(out_, blocks_[next], is_string_);
      } catch (...) {
        {
          const std::lock_guard lock(mutex_);
          error_ = std::current_exception();
          failed_.store(true, std::memory_order_release);
        }
        free_.notify_one();
        return;
      }
      {
        const std::lock_guard lock(mutex_);
        --queued_;
      }
      free_.notify_one();
    }
  }

  TextOut& out_;
  std::span<const unsigned char> is_string_;
  std::array<RowBlock, kBlocks> blocks_;
  std::size_t filling_ = 0;  // the run's thread's alone
  std::mutex mutex_;
  std::condition_variable filled_;  // the writer waits for a block, or the end
  std::condition_variable free_;    // the run waits for a free block
  std::size_t queued_ = 0;          // handed over, not yet written (guarded by mutex_)
  bool ending_ = false;             // no block comes after the queued ones (guarded)
  bool abandoned_ = false;          // the queued ones are dropped (guarded)
  std::exception_ptr error_;        // set once, before failed_
  std::atomic<bool> failed_{false};
  std::thread thread_;  // last: started once everything it uses is made
};

CsvWriter::CsvWriter(const std::filesystem::path& file)
    : owned_(std::make_unique<AtomicFile>(file)), out_(*owned_) {}

CsvWriter::CsvWriter(std::FILE* stream, std::string label) : out_(stream, std::move(label)) {}

CsvWriter::~CsvWriter() = default;

void CsvWriter::on_start(std::span<const Channel> channels) {
  started_ = true;
  channel_count_ = channels.size();
  slots_.clear();
  is_string_.clear();
  for (const auto& channel : channels) {
    slots_.push_back(channel.slot);
    is_string_.push_back(channel.is_string() ? 1 : 0);
  }
  out_.put_quoted("time");
  for (const auto& channel : channels) {
    out_.put(',');
    out_.put_quoted(channel.name);
  }
  out_.end_row();
  const std::size_t width = 1 + channel_count_;
  row_.capacity = 1;
  row_.values.assign(width, 0.0);
  // A pipe, terminal or FIFO gets every row as it is made, checked on the run's thread: a
  // closed reader ends the run at that row.
  if (out_.each_row()) return;
  try {
    thread_ = std::make_unique<WriterThread>(out_, is_string_,
                                             std::max<std::size_t>(1, kBlockBytes / (sizeof(double) * width)));
  } catch (const std::system_error&) {
    // No thread to be had (a thread limit): the rows are formatted on the run's thread.
  }
}

void CsvWriter::copy_row(RowBlock& block, double time, const Sample& sample) const {
  double* row = block.values.data() + block.rows * (1 + channel_count_);
  row[0] = time;
  for (std::size_t c = 0; c < channel_count_; ++c) {
    if (is_string_[c] != 0) {
      block.text.append(sample.strings[slots_[c]]);
      block.text_ends.push_back(block.text.size());
    } else {
      row[1 + c] = sample.numbers[slots_[c]];
    }
  }
  ++block.rows;
}

void CsvWriter::format_rows(TextOut& out, const RowBlock& block, std::span<const unsigned char> is_string) {
  const std::size_t width = 1 + is_string.size();
  const std::string_view text = block.text;
  std::size_t string_index = 0;
  std::size_t text_begin = 0;
  for (std::size_t r = 0; r < block.rows; ++r) {
    const double* row = block.values.data() + r * width;
    out.put_number(row[0]);
    for (std::size_t c = 0; c < is_string.size(); ++c) {
      out.put(',');
      if (is_string[c] != 0) {
        const std::size_t end = block.text_ends[string_index++];
        out.put_quoted(text.substr(text_begin, end - text_begin));
        text_begin = end;
      } else {
        out.put_number(row[1 + c]);
      }
    }
    // Checked: a full block, or every row to a pipe (EPIPE from a closed reader, SIGPIPE
    // ignored), throws here; on the run's thread that stops the run, on the writer thread it
    // is kept for the next on_step.
    out.end_row();
  }
}

void CsvWriter::on_step(double time, const Sample& sample) {
  if (thread_) {
    thread_->check();
    RowBlock& block = thread_->filling();
    copy_row(block, time, sample);
    if (block.rows == block.capacity) thread_->hand_over();
    return;
  }
  row_.clear();
  copy_row(row_, time, sample);
  format_rows(out_, row_, is_string_);
}

void CsvWriter::on_end(double, RunEnd how) {
  if (thread_) {
    // Every row written, or the writer's error thrown, before anything is committed; the
    // thread is gone either way.
    const std::unique_ptr<WriterThread> thread = std::move(thread_);
    thread->finish();
  }
  if (owned_) {
    if (!started_ || owned_->committed()) return;
    out_.flush();
    if (how == RunEnd::Failed) {
      failed_rows_ = owned_->commit_failed_run();
    } else {
      owned_->commit();
    }
    return;
  }
  out_.flush_stream();
}

}  // namespace dualcap::master
