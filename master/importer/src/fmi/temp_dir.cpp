#include "dualcap/master/fmi/temp_dir.hpp"

#include <cerrno>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace dualcap::master {
namespace {

std::filesystem::path default_parent() {
  const char* tmpdir = std::getenv("TMPDIR");
  return (tmpdir != nullptr && *tmpdir != '\0') ? std::filesystem::path(tmpdir) : "/tmp";
}

// mkdtemp of <parent>/<prefix>XXXXXX; the parent made absolute first, so that nothing after
// mkdtemp can throw and leak the directory.
std::filesystem::path make_directory(std::string_view prefix, const std::filesystem::path& parent) {
  const std::filesystem::path base = std::filesystem::absolute(parent.empty() ? default_parent() : parent);
  std::string pattern = (base / std::string(prefix)).string() + "XXXXXX";
  std::vector<char> buffer(pattern.begin(), pattern.end());
  buffer.push_back('\0');
  if (mkdtemp(buffer.data()) == nullptr) {
    const int error = errno;
    throw std::runtime_error("cannot create a temporary directory in " + base.string() + ": " +
                             std::generic_category().message(error));
  }
  return std::filesystem::path(buffer.data());
}

}  // namespace

TempDir::TempDir(std::string_view prefix, const std::filesystem::path& parent)
    : path_(make_directory(prefix, parent)), cleanup_(path_) {}

TempDir::~TempDir() {
  // Remove first, unregister after (cleanup_ goes after this body): a signal in between finds
  // the tree still registered.
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

}  // namespace dualcap::master
