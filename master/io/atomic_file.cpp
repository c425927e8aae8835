#include "dualcap/master/io/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace dualcap::master {
namespace {

std::string reason(int error) { return std::generic_category().message(error); }

// The process's umask without changing it (umask(2) can only be read by setting it, which
// races with other threads): Linux reports it in /proc/self/status.
mode_t current_umask() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("Umask:", 0) == 0) return static_cast<mode_t>(std::strtoul(line.c_str() + 6, nullptr, 8));
  }
  return 022;
}

}  // namespace

AtomicFile::AtomicFile(std::filesystem::path target) : target_(std::move(target)) {
  if (target_.empty()) throw std::runtime_error("cannot write a file without a name");
  std::error_code error;
  if (std::filesystem::is_directory(target_, error)) {
    throw std::runtime_error("cannot write " + target_.string() + ": it is a directory");
  }
  const std::filesystem::path directory = std::filesystem::absolute(target_, error).parent_path();
  // Appended piece by piece (GCC 12 warns falsely on "." + std::string at -O2: PR 105329).
  std::string hidden_name = ".";
  hidden_name += target_.filename().string();
  hidden_name += ".partXXXXXX";
  const std::string pattern = (directory / hidden_name).string();
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  const int fd = mkostemp(name.data(), O_CLOEXEC);
  if (fd < 0) throw std::runtime_error("cannot create " + target_.string() + ": " + reason(errno));
  temporary_ = name.data();
  cleanup_.emplace(temporary_);
  // mkostemp makes the file 0600; a result file gets the mode fopen would give it.
  (void)fchmod(fd, static_cast<mode_t>(0666 & ~current_umask()));
  stream_.reset(fdopen(fd, "w"));
  if (!stream_) {
    const int e = errno;
    close(fd);
    unlink(temporary_.c_str());
    throw std::runtime_error("cannot create " + target_.string() + ": " + reason(e));
  }
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  stream_.reset();
  if (!temporary_.empty()) unlink(temporary_.c_str());
  // cleanup_ unregisters after the unlink: a signal in between still finds the file registered.
}

void AtomicFile::write(std::string_view text) {
  if (!stream_) throw std::logic_error("AtomicFile::write after commit");
  if (std::fwrite(text.data(), 1, text.size(), stream_.get()) != text.size()) {
    throw std::runtime_error("cannot write " + target_.string() + ": " + reason(errno));
  }
}

void AtomicFile::check() const {
  if (stream_ && std::ferror(stream_.get()) != 0) {
    throw std::runtime_error("cannot write " + target_.string() + ": " + reason(errno));
  }
}

void AtomicFile::commit() {
  if (!stream_) throw std::logic_error("AtomicFile committed twice");
  std::FILE* file = stream_.get();
  const bool written = std::fflush(file) == 0 && std::ferror(file) == 0 && fsync(fileno(file)) == 0;
  const int write_error = errno;
  const bool closed = std::fclose(stream_.release()) == 0;
  if (!written || !closed) throw std::runtime_error("cannot write " + target_.string() + ": " + reason(write_error));
  if (std::rename(temporary_.c_str(), target_.c_str()) != 0) {
    throw std::runtime_error("cannot write " + target_.string() + ": " + reason(errno));
  }
  committed_ = true;
  cleanup_.reset();
}

void write_file_atomically(const std::filesystem::path& target, std::string_view content) {
  AtomicFile file(target);
  file.write(content);
  file.commit();
}

bool same_file(const std::filesystem::path& a, const std::filesystem::path& b) {
  std::error_code error;
  if (std::filesystem::equivalent(a, b, error)) return true;
  // Not both existing: compare what the names would resolve to.
  const auto left = std::filesystem::weakly_canonical(a, error);
  if (error) return false;
  const auto right = std::filesystem::weakly_canonical(b, error);
  return !error && left == right;
}

void refuse_output_naming_input(const std::filesystem::path& output, std::initializer_list<std::filesystem::path> inputs,
                                std::string_view what) {
  for (const auto& input : inputs) {
    if (input.empty()) continue;
    if (same_file(output, input)) {
      throw std::invalid_argument(std::string(what) + " " + output.string() + " is the input " + input.string() +
                                  ": writing the results would destroy it; choose another output file");
    }
  }
}

}  // namespace dualcap::master
