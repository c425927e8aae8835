#include "dualcap/master/fmi/resource_uri.hpp"

#include <stdexcept>

namespace dualcap::master {

std::string file_uri(const std::filesystem::path& absolute_path) {
  if (!absolute_path.is_absolute()) {
    throw std::invalid_argument("file_uri: path must be absolute (got " + absolute_path.string() + ")");
  }
  constexpr char hex[] = "0123456789ABCDEF";
  std::string uri = "file://";
  for (const char c : absolute_path.string()) {
    const auto byte = static_cast<unsigned char>(c);
    const bool unreserved = (byte >= 'A' && byte <= 'Z') || (byte >= 'a' && byte <= 'z') ||
                            (byte >= '0' && byte <= '9') || byte == '-' || byte == '.' ||
                            byte == '_' || byte == '~' || byte == '/';
    if (unreserved) {
      uri += c;
    } else {
      uri += '%';
      uri += hex[byte >> 4];
      uri += hex[byte & 0x0F];
    }
  }
  return uri;
}

}  // namespace dualcap::master
