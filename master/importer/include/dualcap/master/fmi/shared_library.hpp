// An FMU binary opened with dlopen(RTLD_NOW | RTLD_LOCAL): every symbol is bound at load time
// (a missing dependency fails here, not in the middle of a run) and nothing it exports can
// interpose on another FMU's symbols of the same name.
#pragma once

#include <filesystem>
#include <string_view>

namespace dualcap::master {

class SharedLibrary {
 public:
  // Throws LoadError with dlerror()'s message.
  explicit SharedLibrary(const std::filesystem::path& path);
  ~SharedLibrary();
  SharedLibrary(SharedLibrary&& other) noexcept;
  SharedLibrary& operator=(SharedLibrary&& other) noexcept;
  SharedLibrary(const SharedLibrary&) = delete;
  SharedLibrary& operator=(const SharedLibrary&) = delete;

  // nullptr when the library does not export `name` (name must be NUL-terminated).
  [[nodiscard]] void* symbol(const char* name) const noexcept;
  [[nodiscard]] const std::filesystem::path& path() const noexcept { return path_; }

 private:
  std::filesystem::path path_;
  void* handle_ = nullptr;
};

}  // namespace dualcap::master
