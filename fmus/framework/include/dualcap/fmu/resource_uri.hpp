// fmuResourceLocation is a URI (docs/MODEL.md §6): "file:///abs/path", "file:/abs/path" or
// "file://localhost/abs/path", percent-encoded.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace dualcap::fmu {

// The local path the URI names; nullopt for another scheme, a remote host or a bad escape.
std::optional<std::string> file_uri_to_path(std::string_view uri);

}  // namespace dualcap::fmu
