// The sweep and reproduction libraries work with parameter names and values: apart from the two
// engines, which turn a point into a run, none of their files reaches a header of the physics
// libraries (plant/, contact/, controller/), directly or through the headers it includes.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const fs::path kSource = DUALCAP_SOURCE_DIR;

// Every folder named include/ in the source tree (the libraries' public headers).
std::vector<fs::path> include_roots() {
  std::vector<fs::path> roots;
  for (auto it = fs::recursive_directory_iterator(kSource); it != fs::recursive_directory_iterator(); ++it) {
    const std::string name = it->path().filename().string();
    if (it->is_directory() && (name == "build" || name.front() == '.')) {
      it.disable_recursion_pending();
    } else if (it->is_directory() && name == "include") {
      roots.push_back(it->path());
      it.disable_recursion_pending();
    }
  }
  return roots;
}

// The project's files that `file` reaches through its quoted includes, itself included.
std::set<fs::path> reached(const fs::path& file, const std::vector<fs::path>& roots) {
  static const std::regex include_line(R"re(^\s*#\s*include\s*"([^"]+)")re");
  std::set<fs::path> seen;
  std::vector<fs::path> open{fs::canonical(file)};
  while (!open.empty()) {
    const fs::path next = open.back();
    open.pop_back();
    if (!seen.insert(next).second) continue;
    std::ifstream in(next);
    for (std::string line; std::getline(in, line);) {
      std::smatch m;
      if (!std::regex_search(line, m, include_line)) continue;
      std::vector<fs::path> candidates{next.parent_path() / m[1].str()};
      for (const fs::path& root : roots) candidates.push_back(root / m[1].str());
      for (const fs::path& c : candidates) {
        if (fs::is_regular_file(c)) {
          open.push_back(fs::canonical(c));
          break;
        }
      }
    }
  }
  return seen;
}

bool is_physics(const fs::path& file) {
  const std::string relative = fs::relative(file, kSource).generic_string();
  for (const char* library : {"plant/", "contact/", "controller/"}) {
    if (relative.rfind(library, 0) == 0) return true;
  }
  return false;
}

std::vector<fs::path> sources_of(const fs::path& library) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(library)) {
    const auto ext = entry.path().extension();
    if (entry.is_regular_file() && (ext == ".cpp" || ext == ".hpp")) files.push_back(entry.path());
  }
  return files;
}

}  // namespace

TEST(Layering, SweepsAndTheReproductionReachNoPhysicsHeaderButThroughTheEngines) {
  const auto roots = include_roots();
  const std::set<std::string> engines{"direct_engine.cpp", "fmu_engine.cpp"};
  std::size_t checked = 0;
  for (const char* library : {"master/capture/sweep", "master/capture/reproduction"}) {
    for (const fs::path& file : sources_of(kSource / library)) {
      if (engines.count(file.filename().string()) != 0) continue;
      ++checked;
      for (const fs::path& header : reached(file, roots)) {
        EXPECT_FALSE(is_physics(header)) << fs::relative(file, kSource) << " reaches " << fs::relative(header, kSource);
      }
    }
  }
  EXPECT_GT(checked, 40u);
}

TEST(Layering, TheCheckFindsThePhysicsTheEnginesInclude) {
  // The resolver follows includes through other libraries' headers: the in-process engine reaches
  // the controller through direct/setup.hpp.
  const auto files = reached(kSource / "master/capture/sweep/src/direct_engine.cpp", include_roots());
  EXPECT_TRUE(files.count(fs::canonical(kSource / "controller/include/dualcap/controller/capture_controller.hpp")) == 1);
}
