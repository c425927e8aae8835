// The fmuResourceLocation argument of fmi2Instantiate: a file URI (RFC 3986 / RFC 8089) of the
// unpacked resources folder, e.g. "file:///tmp/dualcap-fmu-Ab3x/resources".
#pragma once

#include <filesystem>
#include <string>

namespace dualcap::master {

// "file://" + the absolute path with every byte outside the unreserved set and '/'
// percent-encoded ("a b%" -> "a%20b%25"). No trailing slash (the FMI 2.0 examples have none).
[[nodiscard]] std::string file_uri(const std::filesystem::path& absolute_path);

}  // namespace dualcap::master
