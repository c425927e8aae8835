#include "support/scratch_dir.hpp"

#include <stdlib.h>

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace dualcap::master::testing {

ScratchDir::ScratchDir(const std::string& tag) {
  std::filesystem::create_directories(TEST_SCRATCH_DIR);
  std::string pattern = std::string(TEST_SCRATCH_DIR) + "/" + tag + "-XXXXXX";
  std::vector<char> buffer(pattern.begin(), pattern.end());
  buffer.push_back('\0');
  if (mkdtemp(buffer.data()) == nullptr) throw std::runtime_error("mkdtemp failed for " + pattern);
  path_ = buffer.data();
}

ScratchDir::~ScratchDir() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

bool ScratchDir::empty() const { return std::filesystem::is_empty(path_); }

std::string ScratchDir::listing() const {
  std::string names;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(path_)) {
    names += entry.path().lexically_relative(path_).string() + "\n";
  }
  return names;
}

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  std::ostringstream content;
  content << in.rdbuf();
  return content.str();
}

std::size_t data_rows(const std::filesystem::path& csv) {
  if (!std::filesystem::exists(csv)) return 0;
  std::size_t lines = 0;
  for (const char c : read_text(csv)) lines += c == '\n';
  return lines == 0 ? 0 : lines - 1;
}

void write_text(const std::filesystem::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

}  // namespace dualcap::master::testing
