// Replays the committed fuzz seed corpus (tests/fuzz/corpus/<harness>/) and every input that
// once crashed a harness (tests/fuzz/regressions/<harness>/) through the same harness code, in
// the ordinary build and under the sanitizer stage: a fixed finding stays fixed.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "harnesses.hpp"

namespace dualcap::robustness {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> inputs_of(const fs::path& folder) {
  std::vector<fs::path> files;
  if (!fs::is_directory(folder)) return files;
  for (const auto& entry : fs::directory_iterator(folder)) {
    if (entry.is_regular_file()) files.push_back(entry.path());
  }
  return files;
}

std::vector<std::uint8_t> bytes_of(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class FuzzInputs : public ::testing::TestWithParam<fuzz::Harness> {};

TEST_P(FuzzInputs, SeedsAndPastFindingsAreHandled) {
  const fs::path root(DUALCAP_FUZZ_DIR);
  const auto seeds = inputs_of(root / "corpus" / GetParam().name);
  EXPECT_FALSE(seeds.empty()) << "no seed corpus for " << GetParam().name;
  auto all = seeds;
  const auto past = inputs_of(root / "regressions" / GetParam().name);
  all.insert(all.end(), past.begin(), past.end());
  for (const auto& file : all) {
    SCOPED_TRACE(file.string());
    const auto data = bytes_of(file);
    GetParam().run({data.data(), data.size()});  // aborts on a finding, throws nothing
  }
}

INSTANTIATE_TEST_SUITE_P(Harnesses, FuzzInputs, ::testing::ValuesIn(fuzz::kHarnesses),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace dualcap::robustness
