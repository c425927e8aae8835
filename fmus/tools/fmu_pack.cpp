// Packs an FMU: a zip archive whose entries are given as <name in archive>=<file on disk>.
//   dualcap_fmu_pack out.fmu modelDescription.xml=... binaries/linux64/X.so=... ...
// Written to a temporary file and renamed, so a failed run never leaves a half archive behind;
// entry times are fixed, so the same inputs give the same archive.
#include <zip.h>

#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

namespace {

constexpr std::time_t kFixedTime = 946684800;  // 2000-01-01T00:00:00Z

struct Entry {
  std::string name;
  std::string path;
};

int fail(const std::string& what) {
  std::cerr << "dualcap_fmu_pack: " << what << '\n';
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) return fail("usage: dualcap_fmu_pack OUT.fmu NAME=FILE...");
  const std::filesystem::path out = argv[1];
  std::vector<Entry> entries;
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto eq = arg.find('=');
    if (eq == std::string::npos || eq == 0) return fail("not NAME=FILE: " + arg);
    entries.push_back({arg.substr(0, eq), arg.substr(eq + 1)});
    if (!std::filesystem::is_regular_file(entries.back().path)) {
      return fail("no such file: " + entries.back().path);
    }
  }
  std::filesystem::create_directories(out.parent_path().empty() ? "." : out.parent_path());
  const std::filesystem::path tmp = out.string() + ".tmp";
  std::filesystem::remove(tmp);

  int error = 0;
  zip_t* archive = zip_open(tmp.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &error);
  if (archive == nullptr) return fail("cannot create " + tmp.string());
  for (const Entry& e : entries) {
    zip_source_t* src = zip_source_file(archive, e.path.c_str(), 0, -1);
    if (src == nullptr) {
      zip_discard(archive);
      return fail("cannot read " + e.path);
    }
    const zip_int64_t index = zip_file_add(archive, e.name.c_str(), src, ZIP_FL_ENC_UTF_8);
    if (index < 0) {
      zip_source_free(src);
      const std::string why = zip_strerror(archive);
      zip_discard(archive);
      return fail("cannot add " + e.name + ": " + why);
    }
    zip_set_file_compression(archive, static_cast<zip_uint64_t>(index), ZIP_CM_DEFLATE, 9);
    zip_file_set_mtime(archive, static_cast<zip_uint64_t>(index), kFixedTime, 0);
  }
  if (zip_close(archive) != 0) {
    const std::string why = zip_strerror(archive);
    zip_discard(archive);
    return fail("cannot write " + tmp.string() + ": " + why);
  }
  std::filesystem::rename(tmp, out);
  return 0;
}
