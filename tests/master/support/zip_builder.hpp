// Writes zip archives with libzip, including hostile ones (traversal names, symlink entries,
// lying sizes) that no well-behaved tool would produce.
#pragma once

#include <cstdint>
#include <deque>
#include <filesystem>
#include <string>
#include <string_view>

struct zip;

namespace dualcap::master::testing {

class ZipBuilder {
 public:
  explicit ZipBuilder(const std::filesystem::path& file);
  ~ZipBuilder();
  ZipBuilder(const ZipBuilder&) = delete;
  ZipBuilder& operator=(const ZipBuilder&) = delete;

  ZipBuilder& file(const std::string& name, std::string content);
  ZipBuilder& file_from(const std::string& name, const std::filesystem::path& source);
  ZipBuilder& directory(const std::string& name);
  // An entry whose external attributes mark it as a Unix symbolic link to `target`.
  ZipBuilder& symlink(const std::string& name, const std::string& target);
  void close();  // writes the archive

 private:
  std::filesystem::path path_;
  zip* archive_ = nullptr;
  std::deque<std::string> contents_;  // libzip reads the buffers at close()
};

// Rewrites the uncompressed size that the central directory and the local header declare for
// `entry` (the data stay as they are).
void patch_declared_size(const std::filesystem::path& file, std::string_view entry, std::uint32_t size);

// A complete FMU around a test binary: modelDescription.xml text + binaries/linux64/<id>.so.
void write_fmu(const std::filesystem::path& file, const std::string& model_description,
               const std::filesystem::path& binary, const std::string& model_identifier);

}  // namespace dualcap::master::testing
