// Unpacking an FMU (a zip archive) without trusting it: every entry is checked before anything
// is written, and no entry can land outside the target directory or exhaust the disk.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace dualcap::master {

struct ArchiveLimits {
  std::size_t max_entries = 10'000;
  std::uint64_t max_entry_size = std::uint64_t{512} << 20;  // 512 MiB, uncompressed
  std::uint64_t max_total_size = std::uint64_t{2} << 30;    // 2 GiB, uncompressed
  // Path components per entry; keeps the signal-time clean-up of TempDir complete.
  std::size_t max_depth = 24;
};

// Why an entry name is unsafe to extract ("is an absolute path", ...), nullopt when it is safe.
[[nodiscard]] std::optional<std::string> unsafe_entry_name(std::string_view name);

// Extracts the zip at `archive` into `directory` (which must exist). Throws LoadError naming
// the archive and, for a refused entry, the entry and the reason. Files are created 0600 with
// O_EXCL | O_NOFOLLOW, directories 0700.
void extract_archive(const std::filesystem::path& archive, const std::filesystem::path& directory,
                     const ArchiveLimits& limits = {});

}  // namespace dualcap::master
