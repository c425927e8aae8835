#include "dualcap/master/fmi/archive.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zip.h>

#include <cctype>
#include <cerrno>
#include <memory>
#include <string>
#include <system_error>
#include <vector>

#include "dualcap/master/errors.hpp"
#include "dualcap/master/model/value_text.hpp"

namespace dualcap::master {
namespace {

struct ZipCloser {
  void operator()(zip_t* archive) const noexcept { zip_discard(archive); }
};
struct ZipFileCloser {
  void operator()(zip_file_t* file) const noexcept { zip_fclose(file); }
};
using ZipArchive = std::unique_ptr<zip_t, ZipCloser>;
using ZipFile = std::unique_ptr<zip_file_t, ZipFileCloser>;

class FileDescriptor {
 public:
  explicit FileDescriptor(int fd) noexcept : fd_(fd) {}
  ~FileDescriptor() {
    if (fd_ >= 0) close(fd_);
  }
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  [[nodiscard]] int get() const noexcept { return fd_; }
  // close() can report a write error (e.g. a full disk on NFS); we want it.
  int release_and_close() noexcept {
    const int result = close(fd_);
    fd_ = -1;
    return result;
  }

 private:
  int fd_;
};


// Components of a safe name without empty and "." parts: "a//./b" and "a/b" are one file.
std::vector<std::string_view> components(std::string_view name) {
  std::vector<std::string_view> parts;
  std::size_t begin = 0;
  while (begin <= name.size()) {
    const std::size_t end = std::min(name.find('/', begin), name.size());
    const std::string_view part = name.substr(begin, end - begin);
    if (!part.empty() && part != ".") parts.push_back(part);
    begin = end + 1;
  }
  return parts;
}

struct Entry {
  zip_uint64_t index = 0;
  std::string name;
  std::string relative;  // normalized path below the target directory
  bool is_directory = false;
  zip_uint64_t size = 0;
};

}  // namespace

std::optional<std::string> unsafe_entry_name(std::string_view name) {
  if (name.empty()) return "has an empty name";
  if (name.find('\0') != std::string_view::npos) return "contains a NUL character";
  if (name.find('\\') != std::string_view::npos) return "contains a backslash";
  if (name.front() == '/') return "is an absolute path";
  if (name.size() >= 2 && std::isalpha(static_cast<unsigned char>(name[0])) && name[1] == ':') {
    return "starts with a drive letter";
  }
  for (const auto part : components(name)) {
    if (part == "..") return "contains a \"..\" component";
  }
  if (components(name).empty()) return "names no file";
  return std::nullopt;
}

void extract_archive(const std::filesystem::path& archive, const std::filesystem::path& directory,
                     const ArchiveLimits& limits) {
  const std::string label = archive.string();
  auto fail = [&](const std::string& reason) -> void { throw LoadError(label + ": " + reason); };
  auto refuse = [&](const std::string& entry, const std::string& reason) -> void {
    throw LoadError(label + ": refusing archive entry " + model::in_quotes(entry) + ": it " + reason);
  };

  std::error_code status_error;
  const auto status = std::filesystem::status(archive, status_error);
  if (status_error || !std::filesystem::exists(status)) fail("no such file");
  if (!std::filesystem::is_regular_file(status)) fail("not a regular file");

  int open_error = 0;
  ZipArchive zip(zip_open(archive.c_str(), ZIP_RDONLY, &open_error));
  if (!zip) {
    zip_error_t error;
    zip_error_init_with_code(&error, open_error);
    const std::string reason = zip_error_strerror(&error);
    zip_error_fini(&error);
    fail("cannot open as a zip archive: " + reason);
  }

  const zip_int64_t count = zip_get_num_entries(zip.get(), 0);
  if (count < 0) fail("cannot read the zip directory");
  if (static_cast<zip_uint64_t>(count) > limits.max_entries) {
    fail("the archive has " + std::to_string(count) + " entries, more than the limit of " +
         std::to_string(limits.max_entries));
  }

  // Check everything before writing anything: a refused archive leaves no partial tree.
  std::vector<Entry> entries;
  entries.reserve(static_cast<std::size_t>(count));
  zip_uint64_t total = 0;
  for (zip_uint64_t i = 0; i < static_cast<zip_uint64_t>(count); ++i) {
    zip_stat_t stat;
    zip_stat_init(&stat);
    if (zip_stat_index(zip.get(), i, 0, &stat) != 0 || !(stat.valid & ZIP_STAT_NAME) ||
        !(stat.valid & ZIP_STAT_SIZE)) {
      fail("cannot read entry " + std::to_string(i) + " of the zip directory: " +
           zip_strerror(zip.get()));
    }
    Entry entry;
    entry.index = i;
    entry.name = stat.name;
    if (const auto reason = unsafe_entry_name(entry.name)) refuse(entry.name, *reason);
    const auto parts = components(entry.name);
    if (parts.size() > limits.max_depth) {
      refuse(entry.name, "is nested " + std::to_string(parts.size()) + " levels deep, more than the limit of " +
                             std::to_string(limits.max_depth));
    }
    for (const auto part : parts) {
      if (!entry.relative.empty()) entry.relative += '/';
      entry.relative += part;
    }
    entry.is_directory = entry.name.back() == '/';

    zip_uint8_t system = 0;
    zip_uint32_t attributes = 0;
    if (zip_file_get_external_attributes(zip.get(), i, 0, &system, &attributes) == 0) {
      if (system == ZIP_OPSYS_UNIX) {
        const mode_t type = (attributes >> 16) & S_IFMT;
        if (type == S_IFLNK) refuse(entry.name, "is a symbolic link");
        if (type != 0 && type != S_IFREG && type != S_IFDIR) {
          refuse(entry.name, "is a special file (device, FIFO or socket)");
        }
        if (type == S_IFDIR) entry.is_directory = true;
      } else if ((system == ZIP_OPSYS_DOS || system == ZIP_OPSYS_WINDOWS_NTFS || system == ZIP_OPSYS_VFAT) &&
                 (attributes & 0x400u) != 0) {  // FILE_ATTRIBUTE_REPARSE_POINT: a Windows link
        refuse(entry.name, "is a Windows reparse point (link)");
      }
    }

    entry.size = stat.size;
    if (entry.size > limits.max_entry_size) {
      refuse(entry.name, "declares " + std::to_string(entry.size) + " bytes, more than the limit of " +
                             std::to_string(limits.max_entry_size) + " bytes per entry");
    }
    total += entry.size;
    if (total > limits.max_total_size) {
      refuse(entry.name, "brings the archive to " + std::to_string(total) +
                             " bytes, more than the limit of " + std::to_string(limits.max_total_size) +
                             " bytes in total");
    }
    entries.push_back(std::move(entry));
  }

  std::vector<char> buffer(64 * 1024);
  for (const auto& entry : entries) {
    const std::filesystem::path target = directory / entry.relative;
    std::error_code error;
    if (entry.is_directory) {
      std::filesystem::create_directories(target, error);
      if (error) refuse(entry.name, "cannot be created: " + error.message());
      std::filesystem::permissions(target, std::filesystem::perms::owner_all, error);
      continue;
    }
    std::filesystem::create_directories(target.parent_path(), error);
    if (error) refuse(entry.name, "cannot be created: " + error.message());

    ZipFile in(zip_fopen_index(zip.get(), entry.index, 0));
    if (!in) refuse(entry.name, std::string("cannot be read: ") + zip_strerror(zip.get()));
    FileDescriptor out(open(target.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0600));
    if (out.get() < 0) {
      const int code = errno;
      refuse(entry.name, code == EEXIST ? std::string("appears twice in the archive")
                                        : "cannot be created: " + std::generic_category().message(code));
    }
    zip_uint64_t written = 0;
    for (;;) {
      const zip_int64_t n = zip_fread(in.get(), buffer.data(), buffer.size());
      if (n < 0) refuse(entry.name, std::string("cannot be read: ") + zip_file_strerror(in.get()));
      if (n == 0) break;
      written += static_cast<zip_uint64_t>(n);
      // The declared size was checked against the limits; data beyond it is a lie.
      if (written > entry.size) refuse(entry.name, "holds more data than its declared size");
      for (zip_int64_t done = 0; done < n;) {
        const ssize_t w = write(out.get(), buffer.data() + done, static_cast<std::size_t>(n - done));
        if (w < 0) {
          if (errno == EINTR) continue;
          refuse(entry.name, "cannot be written: " + std::generic_category().message(errno));
        }
        done += w;
      }
    }
    if (written != entry.size) refuse(entry.name, "holds less data than its declared size");
    if (out.release_and_close() != 0) {
      refuse(entry.name, "cannot be written: " + std::generic_category().message(errno));
    }
  }
}

}  // namespace dualcap::master
