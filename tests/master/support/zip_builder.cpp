#include "support/zip_builder.hpp"

#include <sys/stat.h>
#include <zip.h>

#include <cstring>
#include <stdexcept>
#include <vector>

#include "support/scratch_dir.hpp"

namespace dualcap::master::testing {

ZipBuilder::ZipBuilder(const std::filesystem::path& file) : path_(file) {
  int error = 0;
  archive_ = zip_open(file.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &error);
  if (archive_ == nullptr) throw std::runtime_error("zip_open failed for " + file.string());
}

ZipBuilder::~ZipBuilder() {
  if (archive_ != nullptr) zip_discard(archive_);
}

ZipBuilder& ZipBuilder::file(const std::string& name, std::string content) {
  contents_.push_back(std::move(content));
  const auto& data = contents_.back();
  zip_source_t* source = zip_source_buffer(archive_, data.data(), data.size(), 0);
  if (source == nullptr || zip_file_add(archive_, name.c_str(), source, ZIP_FL_ENC_UTF_8) < 0) {
    if (source != nullptr) zip_source_free(source);
    throw std::runtime_error("cannot add " + name + ": " + zip_strerror(archive_));
  }
  return *this;
}

ZipBuilder& ZipBuilder::file_from(const std::string& name, const std::filesystem::path& source) {
  return file(name, read_text(source));
}

ZipBuilder& ZipBuilder::directory(const std::string& name) {
  if (zip_dir_add(archive_, name.c_str(), ZIP_FL_ENC_UTF_8) < 0) {
    throw std::runtime_error("cannot add directory " + name + ": " + zip_strerror(archive_));
  }
  return *this;
}

ZipBuilder& ZipBuilder::symlink(const std::string& name, const std::string& target) {
  file(name, target);
  const auto index = zip_name_locate(archive_, name.c_str(), 0);
  const zip_uint32_t mode = S_IFLNK | 0777;
  if (index < 0 || zip_file_set_external_attributes(archive_, static_cast<zip_uint64_t>(index), 0,
                                                    ZIP_OPSYS_UNIX, mode << 16) != 0) {
    throw std::runtime_error("cannot mark " + name + " as a symlink");
  }
  return *this;
}

void ZipBuilder::close() {
  if (zip_close(archive_) != 0) throw std::runtime_error("zip_close failed: " + std::string(zip_strerror(archive_)));
  archive_ = nullptr;
}

namespace {

std::uint32_t read32(const std::string& bytes, std::size_t at) {
  std::uint32_t value = 0;
  for (int i = 3; i >= 0; --i) value = (value << 8) | static_cast<unsigned char>(bytes[at + static_cast<std::size_t>(i)]);
  return value;
}
std::uint16_t read16(const std::string& bytes, std::size_t at) {
  return static_cast<std::uint16_t>(static_cast<unsigned char>(bytes[at]) |
                                    (static_cast<unsigned char>(bytes[at + 1]) << 8));
}
void write32(std::string& bytes, std::size_t at, std::uint32_t value) {
  for (int i = 0; i < 4; ++i) bytes[at + static_cast<std::size_t>(i)] = static_cast<char>((value >> (8 * i)) & 0xFF);
}

}  // namespace

void patch_declared_size(const std::filesystem::path& file, std::string_view entry, std::uint32_t size) {
  std::string bytes = read_text(file);
  const auto eocd = bytes.rfind(std::string("PK\x05\x06", 4));
  if (eocd == std::string::npos) throw std::runtime_error("no end of central directory");
  const std::uint16_t entries = read16(bytes, eocd + 10);
  std::size_t at = read32(bytes, eocd + 16);
  for (std::uint16_t i = 0; i < entries; ++i) {
    if (read32(bytes, at) != 0x02014b50u) throw std::runtime_error("bad central directory");
    const std::uint16_t name_length = read16(bytes, at + 28);
    const std::uint16_t extra = read16(bytes, at + 30);
    const std::uint16_t comment = read16(bytes, at + 32);
    const std::string_view name(bytes.data() + at + 46, name_length);
    if (name == entry) {
      write32(bytes, at + 24, size);
      const std::uint32_t local = read32(bytes, at + 42);
      write32(bytes, local + 22, size);
      write_text(file, bytes);
      return;
    }
    at += 46u + name_length + extra + comment;
  }
  throw std::runtime_error("no entry " + std::string(entry));
}

void write_fmu(const std::filesystem::path& file, const std::string& model_description,
               const std::filesystem::path& binary, const std::string& model_identifier) {
  ZipBuilder zip(file);
  zip.file("modelDescription.xml", model_description);
  zip.file_from("binaries/linux64/" + model_identifier + ".so", binary);
  zip.close();
}

}  // namespace dualcap::master::testing
