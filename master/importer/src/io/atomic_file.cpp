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

// The file a name stands for once its symbolic links are followed, also when the last link
// dangles (the file it names is then created); links that loop are left to the open to refuse.
std::filesystem::path follow_links(const std::filesystem::path& name) {
  std::error_code error;
  if (std::filesystem::exists(name, error)) {
    const auto real = std::filesystem::canonical(name, error);
    return error ? name : real;
  }
  std::filesystem::path current = name;
  for (int hop = 0; hop < 40 && std::filesystem::is_symlink(current, error); ++hop) {
    const auto next = std::filesystem::read_symlink(current, error);
    if (error) break;
    current = next.is_absolute() ? next : current.parent_path() / next;
  }
  return current;
}

}  // namespace

AtomicFile::AtomicFile(std::filesystem::path target) : target_(std::move(target)) {
  if (target_.empty()) throw std::runtime_error("cannot write a file without a name");
  std::error_code error;
  const auto status = std::filesystem::status(target_, error);
  if (std::filesystem::is_directory(status)) {
    throw std::runtime_error("cannot write " + target_.string() + ": it is a directory");
  }
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
    // A device, a FIFO, a terminal: replacing it would destroy it (and a FIFO's reader would
    // never see the content), so it is written in place.
    const int fd = open(target_.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY);
    if (fd < 0) throw std::runtime_error("cannot write " + target_.string() + ": " + reason(errno));
    stream_.reset(fdopen(fd, "w"));
    if (!stream_) {
      const int e = errno;
      ::close(fd);
      throw std::runtime_error("cannot write " + target_.string() + ": " + reason(e));
    }
    return;
  }
  resolved_ = follow_links(target_);
  const std::filesystem::path directory = std::filesystem::absolute(resolved_, error).parent_path();
  // Appended piece by piece (GCC 12 warns falsely on "." + std::string at -O2: PR 105329).
  std::string hidden_name = ".";
  hidden_name += resolved_.filename().string();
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
    ::close(fd);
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
  if (!stream_) throw std::logic_error("AtomicFile::write after close");
  if (std::fwrite(text.data(), 1, text.size(), stream_.get()) != text.size()) {
    throw std::runtime_error("cannot write " + target_.string() + ": " + reason(errno));
  }
}

void AtomicFile::check() const {
  if (stream_ && std::ferror(stream_.get()) != 0) {
    throw std::runtime_error("cannot write " + target_.string() + ": " + reason(errno));
  }
}

void AtomicFile::close() {
  if (!stream_) return;
  std::FILE* file = stream_.get();
  bool written = std::fflush(file) == 0 && std::ferror(file) == 0;
  // A device or FIFO cannot be synced (EINVAL), and has nothing to sync.
  if (written && !direct()) written = fsync(fileno(file)) == 0;
  const int write_error = errno;
  const bool closed = std::fclose(stream_.release()) == 0;
  if (!written || !closed) throw std::runtime_error("cannot write " + target_.string() + ": " + reason(write_error));
}

void AtomicFile::commit() { put_in_place(resolved_); }

std::filesystem::path AtomicFile::commit_failed_run() {
  // Beside the name the caller gave, unless that is a link: then beside the file it names.
  const bool link = std::filesystem::is_symlink(target_);
  const std::filesystem::path kept = direct() ? std::filesystem::path() : failed_run_name(link ? resolved_ : target_);
  put_in_place(kept);
  return kept;
}

void AtomicFile::put_in_place(const std::filesystem::path& name) {
  if (committed_) throw std::logic_error("AtomicFile committed twice");
  close();
  if (!direct() && std::rename(temporary_.c_str(), name.c_str()) != 0) {
    throw std::runtime_error("cannot write " + name.string() + ": " + reason(errno));
  }
  committed_ = true;
  cleanup_.reset();
}

std::filesystem::path failed_run_name(const std::filesystem::path& output) {
  std::filesystem::path name = output.stem();
  name += ".failed";
  name += output.extension();
  return output.parent_path() / name;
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

void refuse_output_naming_input(const std::filesystem::path& output, std::span<const std::filesystem::path> inputs,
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
