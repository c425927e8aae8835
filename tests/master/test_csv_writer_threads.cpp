// The results CSV written beside the run (a writer thread, to a regular file) against the same
// rows written on the run's thread (to a stream that is not a regular file): the same bytes; a
// write error on the writer thread thrown by the run's next on_step; a writer destroyed without
// on_end; several writers at once. Also run under ThreadSanitizer (.ci/sanitizers: the suite's
// name holds "Thread").
#include <gtest/gtest.h>

#include <pthread.h>
#include <signal.h>
#include <sys/resource.h>

#include <array>
#include <bit>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <thread>
#include <vector>

#include "dualcap/master/observer/csv_writer.hpp"
#include "support/scratch_dir.hpp"

namespace dualcap::master {
namespace {

using model::VariableType;

// Channels whose slots are not their order (a system's are not), two of them strings.
std::vector<Channel> mixed_channels() {
  return {{"x", VariableType::Real, "m", 3},     {"say \"hi\"", VariableType::String, "", 1},
          {"n", VariableType::Integer, "", 0},   {"on", VariableType::Boolean, "", 2},
          {"empty", VariableType::String, "", 0}, {"v", VariableType::Real, "m/s", 1},
          {"mode", VariableType::Enumeration, "", 4}};
}

// The values of row `r`: doubles from their bits (every exponent, no inf or NaN), small
// integers, booleans, and strings with quotes, commas, none at all, and one of 1.5 MiB (longer
// than TextOut's block).
struct RowSource {
  std::array<double, 5> numbers{};
  std::array<std::string, 2> texts;
  std::array<std::string_view, 2> views;

  void make(std::size_t r) {
    std::uint64_t bits = 0x9E3779B97F4A7C15ULL * (r + 1);
    bits ^= bits >> 29;
    double value = std::bit_cast<double>(bits);
    if (!std::isfinite(value)) value = static_cast<double>(r) / 7.0;
    numbers = {static_cast<double>(static_cast<int>(r % 2001) - 1000), static_cast<double>(r) * 0.001,
               static_cast<double>(r % 2), value, static_cast<double>(r % 5)};
    texts[0] = r % 3 == 0 ? "" : (r % 3 == 1 ? "a \"quoted\", comma" : std::string(r % 97, 'z'));
    if (r == 1234) texts[0] = std::string((std::size_t{3} << 19), 'L');  // 1.5 MiB
    texts[1] = std::to_string(r);
    views = {texts[0], texts[1]};
  }
};

// Rows 0 .. rows - 1 of RowSource into `writer` after on_start, at t = r ms.
void step_rows(CsvWriter& writer, const std::vector<Channel>& channels, std::size_t rows) {
  RowSource source;
  for (std::size_t r = 0; r < rows; ++r) {
    source.make(r);
    writer.on_step(static_cast<double>(r) * 0.001, Sample{channels, source.numbers, source.views});
  }
}

// The same, ended with on_end(Completed).
void write_rows(CsvWriter& writer, const std::vector<Channel>& channels, std::size_t rows) {
  step_rows(writer, channels, rows);
  writer.on_end(static_cast<double>(rows) * 0.001, RunEnd::Completed);
}

// The same rows through the run's thread: a memory stream is not a regular file, so every row
// is formatted and written as it is made, without a writer thread.
std::string written_on_the_run_thread(const std::vector<Channel>& channels, std::size_t rows) {
  char* data = nullptr;
  std::size_t size = 0;
  std::FILE* memory = open_memstream(&data, &size);
  if (memory == nullptr) throw std::runtime_error("open_memstream");
  {
    CsvWriter writer(memory, "memory");
    writer.on_start(channels);
    EXPECT_FALSE(writer.writes_beside_the_run());
    write_rows(writer, channels, rows);
  }
  std::fclose(memory);
  std::string text(data, size);
  std::free(data);
  return text;
}

TEST(CsvWriterThread, WritesTheSameBytesAsTheRunThread) {
  testing::ScratchDir scratch("csv-thread");
  const auto channels = mixed_channels();
  // Many blocks, the last one partial, and the producer outrunning the formatter (it waits).
  for (const std::size_t rows : {std::size_t{0}, std::size_t{1}, std::size_t{9999}}) {
    const auto file = scratch.path() / ("out" + std::to_string(rows) + ".csv");
    {
      CsvWriter writer(file);
      writer.on_start(channels);
      EXPECT_TRUE(writer.writes_beside_the_run());
      write_rows(writer, channels, rows);
      EXPECT_FALSE(writer.writes_beside_the_run());
    }
    const std::string expected = written_on_the_run_thread(channels, rows);
    const std::string actual = testing::read_text(file);
    EXPECT_EQ(actual.size(), expected.size()) << rows << " rows";
    EXPECT_TRUE(actual == expected) << rows << " rows: the bytes differ";
  }
}

// A file that may not grow past a limit (RLIMIT_FSIZE, SIGXFSZ ignored: the write fails with
// EFBIG) is a regular file that fails like a full disk, on the writer thread. Restored after.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    getrlimit(RLIMIT_FSIZE, &previous_);
    previous_handler_ = std::signal(SIGXFSZ, SIG_IGN);
    rlimit limit = previous_;
    limit.rlim_cur = bytes;
    if (setrlimit(RLIMIT_FSIZE, &limit) != 0) throw std::runtime_error("setrlimit");
  }
  ~FileSizeLimit() {
    setrlimit(RLIMIT_FSIZE, &previous_);
    std::signal(SIGXFSZ, previous_handler_);
  }
  FileSizeLimit(const FileSizeLimit&) = delete;
  FileSizeLimit& operator=(const FileSizeLimit&) = delete;

 private:
  rlimit previous_{};
  void (*previous_handler_)(int) = SIG_DFL;
};

TEST(CsvWriterThread, AWriteErrorOnTheWriterThreadEndsTheRunAtTheNextStep) {
  testing::ScratchDir scratch("csv-thread");
  const auto file = scratch.path() / "out.csv";
  testing::write_text(file, "precious\n");
  const std::vector<Channel> channels{{"a", VariableType::Real, "", 0}, {"b", VariableType::Real, "", 1}};
  std::string message;
  std::size_t rows = 0;
  {
    const FileSizeLimit limit(64 << 10);
    CsvWriter writer(file);
    writer.on_start(channels);
    ASSERT_TRUE(writer.writes_beside_the_run());
    // 1 MiB of text is written at once, on the writer thread: it fails there, and a later
    // on_step throws (the run never stops waiting for a writer that is gone).
    try {
      for (; rows < 10'000'000; ++rows) {
        const std::array<double, 2> values{1.0 / 3.0 + static_cast<double>(rows), -2.0 / 3.0};
        writer.on_step(static_cast<double>(rows), Sample{channels, values, {}});
      }
    } catch (const std::runtime_error& e) {
      message = e.what();
    }
    // What run() does next: on_end(Failed), whose error it drops for the run's own.
    EXPECT_THROW(writer.on_end(0.0, RunEnd::Failed), std::runtime_error);
  }
  EXPECT_EQ(message, "cannot write " + file.string() + ": " + std::generic_category().message(EFBIG));
  EXPECT_GT(rows, 1000u);  // not at the first row: the 1 MiB block filled first
  EXPECT_LT(rows, 10'000'000u);
  // As without the thread: nothing could be kept, the temporary is gone, the file as it was.
  EXPECT_EQ(testing::read_text(file), "precious\n");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(scratch.path()), {}), 1) << scratch.listing();
}

// The last rows fail when on_end writes them (the run's thread, after the writer's end).
TEST(CsvWriterThread, AWriteErrorAtTheEndIsThrownByOnEnd) {
  testing::ScratchDir scratch("csv-thread");
  const auto file = scratch.path() / "out.csv";
  testing::write_text(file, "precious\n");
  const std::vector<Channel> channels{{"a", VariableType::Real, "", 0}};
  const FileSizeLimit limit(100);
  std::string message;
  {
    CsvWriter writer(file);
    writer.on_start(channels);
    for (int r = 0; r < 100; ++r) {
      const std::array<double, 1> value{1.0 / 3.0};
      writer.on_step(r, Sample{channels, value, {}});
    }
    try {
      writer.on_end(99.0, RunEnd::Completed);
    } catch (const std::runtime_error& e) {
      message = e.what();
    }
  }
  EXPECT_EQ(message, "cannot write " + file.string() + ": " + std::generic_category().message(EFBIG));
  EXPECT_EQ(testing::read_text(file), "precious\n");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(scratch.path()), {}), 1) << scratch.listing();
}

// A run that throws unwinds through the writer without on_end: the thread is stopped and joined
// (with blocks queued and the TextOut's block partly written), the temporary removed.
TEST(CsvWriterThread, UnwindingWithoutOnEndJoinsTheThreadAndLeavesTheFile) {
  testing::ScratchDir scratch("csv-thread");
  const auto file = scratch.path() / "out.csv";
  testing::write_text(file, "precious\n");
  const auto channels = mixed_channels();
  for (const std::size_t rows : {std::size_t{0}, std::size_t{10}, std::size_t{20000}}) {
    try {
      CsvWriter writer(file);
      writer.on_start(channels);
      step_rows(writer, channels, rows);
      throw std::runtime_error("the run failed");
    } catch (const std::runtime_error&) {
    }
    EXPECT_EQ(testing::read_text(file), "precious\n") << rows;
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(scratch.path()), {}), 1) << scratch.listing();
  }
}

// A failed run (the error is the run's, not the writer's) keeps every row beside the file.
TEST(CsvWriterThread, AFailedRunKeepsAllItsRowsBeside) {
  testing::ScratchDir scratch("csv-thread");
  const auto file = scratch.path() / "out.csv";
  testing::write_text(file, "precious\n");
  const auto channels = mixed_channels();
  {
    CsvWriter writer(file);
    writer.on_start(channels);
    step_rows(writer, channels, 3000);
    writer.on_end(2.999, RunEnd::Failed);
    EXPECT_EQ(writer.failed_rows(), scratch.path() / "out.failed.csv");
  }
  EXPECT_EQ(testing::read_text(file), "precious\n");
  EXPECT_TRUE(testing::read_text(scratch.path() / "out.failed.csv") == written_on_the_run_thread(channels, 3000));
}

// The threads of this process named `name` (/proc/self/task/TID/comm).
std::vector<long> threads_named(std::string_view name) {
  std::vector<long> ids;
  for (const auto& entry : std::filesystem::directory_iterator("/proc/self/task")) {
    std::ifstream comm(entry.path() / "comm");
    std::string line;
    if (std::getline(comm, line) && line == name) ids.push_back(std::stol(entry.path().filename().string()));
  }
  return ids;
}

// The signal mask of thread `id`, from /proc (SigBlk, hexadecimal; bit n-1 for signal n).
std::uint64_t blocked_signals(long id) {
  std::ifstream status("/proc/self/task/" + std::to_string(id) + "/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("SigBlk:", 0) == 0) return std::stoull(line.substr(7), nullptr, 16);
  }
  return 0;
}

// Signals sent to the process reach the run's thread, as they did without the writer thread
// (the run's own mask is left as it was); the thread ends with the run.
TEST(CsvWriterThread, TheWriterThreadBlocksTheEndingSignalsAndEndsWithTheRun) {
  testing::ScratchDir scratch("csv-thread");
  sigset_t before;
  pthread_sigmask(SIG_SETMASK, nullptr, &before);
  ASSERT_TRUE(threads_named(CsvWriter::kThreadName).empty());
  CsvWriter writer(scratch.path() / "out.csv");
  const std::vector<Channel> channels{{"a", VariableType::Real, "", 0}};
  writer.on_start(channels);
  const std::vector<long> started = threads_named(CsvWriter::kThreadName);
  ASSERT_EQ(started.size(), 1u);
  // pthread_create starts a thread with every signal blocked and sets the mask it inherits
  // a moment later, from the thread itself.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  const std::uint64_t segv = std::uint64_t{1} << (SIGSEGV - 1);
  std::uint64_t mask = blocked_signals(started[0]);
  for (; (mask & segv) != 0 && std::chrono::steady_clock::now() < deadline; mask = blocked_signals(started[0])) {
    std::this_thread::yield();
  }
  for (const int sig : {SIGINT, SIGTERM, SIGHUP, SIGPIPE, SIGQUIT}) {
    EXPECT_NE(mask & (std::uint64_t{1} << (sig - 1)), 0u) << "signal " << sig;
  }
  for (const int fault : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) {
    EXPECT_EQ(mask & (std::uint64_t{1} << (fault - 1)), 0u) << "signal " << fault;
  }
  sigset_t after;
  pthread_sigmask(SIG_SETMASK, nullptr, &after);
  for (int sig = 1; sig < 32; ++sig) EXPECT_EQ(sigismember(&before, sig), sigismember(&after, sig)) << sig;
  const std::array<double, 1> value{1.0};
  writer.on_step(0.0, Sample{channels, value, {}});
  writer.on_end(0.0, RunEnd::Completed);
  // Joined; the kernel lets the task go a moment after the join returns.
  while (!threads_named(CsvWriter::kThreadName).empty() && std::chrono::steady_clock::now() < deadline + std::chrono::seconds(5)) {
    std::this_thread::yield();
  }
  EXPECT_TRUE(threads_named(CsvWriter::kThreadName).empty()) << "the writer thread outlived on_end";
}

// Writers on several threads at once (a sweep's workers would be), each with its own thread.
TEST(CsvWriterThread, SeveralWritersOnSeveralThreads) {
  testing::ScratchDir scratch("csv-thread");
  const auto channels = mixed_channels();
  constexpr int kWriters = 4;
  const std::size_t rows = 4000;
  std::vector<std::thread> runs;
  for (int w = 0; w < kWriters; ++w) {
    runs.emplace_back([&, w] {
      CsvWriter writer(scratch.path() / ("out" + std::to_string(w) + ".csv"));
      writer.on_start(channels);
      write_rows(writer, channels, rows);
    });
  }
  for (auto& run : runs) run.join();
  const std::string expected = written_on_the_run_thread(channels, rows);
  for (int w = 0; w < kWriters; ++w) {
    EXPECT_TRUE(testing::read_text(scratch.path() / ("out" + std::to_string(w) + ".csv")) == expected) << w;
  }
}

}  // namespace
}  // namespace dualcap::master
