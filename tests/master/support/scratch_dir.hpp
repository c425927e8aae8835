// A fresh, empty directory per test (under the build tree), removed afterwards: tests point
// TMPDIR or LoadOptions::temp_parent at one and check that it is empty after the FMU is gone.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

namespace dualcap::master::testing {

class ScratchDir {
 public:
  // `tag` becomes part of the name (spaces and '%' allowed: they test URI encoding).
  explicit ScratchDir(const std::string& tag = "scratch");
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  [[nodiscard]] const std::filesystem::path& path() const noexcept { return path_; }
  [[nodiscard]] bool empty() const;
  // Names of what is left, for failure messages.
  [[nodiscard]] std::string listing() const;

 private:
  std::filesystem::path path_;
};

std::string read_text(const std::filesystem::path& file);
void write_text(const std::filesystem::path& file, const std::string& text);
// Whole lines after the header line of a CSV file (a row still being written is not counted);
// 0 if the file does not exist.
std::size_t data_rows(const std::filesystem::path& csv);

}  // namespace dualcap::master::testing
