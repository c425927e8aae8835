// Every loading refusal, through the API and through the CLI: the expected message, a non-zero
// exit, and an empty temporary directory afterwards (TMPDIR / temp_parent point at a fresh one).
#include <gtest/gtest.h>

#include <functional>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "dualcap/master/errors.hpp"
#include "dualcap/master/fmi/fmu.hpp"
#include "dualcap/master/fmi/instance.hpp"
#include "support/expect_error.hpp"
#include "support/paths.hpp"
#include "support/run_process.hpp"
#include "support/scratch_dir.hpp"
#include "support/text_edits.hpp"
#include "support/zip_builder.hpp"

namespace dualcap::master {
namespace {

using testing::ScratchDir;
using testing::ZipBuilder;

std::string dahlquist_xml() { return testing::read_text(testing::test_fmu_source("dahlquist.xml")); }

using testing::replaced;

int line_of(const std::string& text, const std::string& fragment) {
  const auto at = text.find(fragment);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

// A good Dahlquist FMU plus one hostile entry.
void dahlquist_plus(const std::filesystem::path& file, const std::function<void(ZipBuilder&)>& extra) {
  ZipBuilder zip(file);
  zip.file("modelDescription.xml", dahlquist_xml());
  zip.file_from("binaries/linux64/dahlquist.so", DAHLQUIST_BINARY);
  extra(zip);
  zip.close();
}

void with_description(const std::filesystem::path& file, const std::string& xml) {
  testing::write_fmu(file, xml, DAHLQUIST_BINARY, "dahlquist");
}

struct Refusal {
  const char* name;
  std::function<void(const std::filesystem::path&)> make;
  std::vector<std::string> fragments;
  bool needs_instance = false;  // refused by fmi2Instantiate, so only `simulate` sees it
};

const std::vector<Refusal>& refusals() {
  static const std::string kMalformed = replaced(dahlquist_xml(), "</ModelVariables>", "</ModelVariable>");
  static const std::vector<Refusal> all{
      {"PathTraversal", [](const auto& f) { dahlquist_plus(f, [](ZipBuilder& z) { z.file("resources/../../evil.txt", "x"); }); },
       {"refusing archive entry \"resources/../../evil.txt\": it contains a \"..\" component"}},
      {"AbsolutePath", [](const auto& f) { dahlquist_plus(f, [](ZipBuilder& z) { z.file("/tmp/dualcap-evil.txt", "x"); }); },
       {"refusing archive entry \"/tmp/dualcap-evil.txt\": it is an absolute path"}},
      {"Backslash", [](const auto& f) { dahlquist_plus(f, [](ZipBuilder& z) { z.file("..\\evil.txt", "x"); }); },
       {"refusing archive entry \"..\\evil.txt\": it contains a backslash"}},
      {"DriveLetter", [](const auto& f) { dahlquist_plus(f, [](ZipBuilder& z) { z.file("C:evil.txt", "x"); }); },
       {"refusing archive entry \"C:evil.txt\": it starts with a drive letter"}},
      {"SymlinkEntry", [](const auto& f) { dahlquist_plus(f, [](ZipBuilder& z) { z.symlink("resources/passwd", "/etc/passwd"); }); },
       {"refusing archive entry \"resources/passwd\": it is a symbolic link"}},
      {"OversizeDeclaredSize",
       [](const auto& f) {
         dahlquist_plus(f, [](ZipBuilder& z) { z.file("resources/big.bin", std::string(1000, 'z')); });
         testing::patch_declared_size(f, "resources/big.bin", 600u << 20);
       },
       {"refusing archive entry \"resources/big.bin\": it declares 629145600 bytes, more than the limit of 536870912 bytes per entry"}},
      {"CorruptZip", [](const auto& f) { testing::write_text(f, std::string(5000, '\x42')); },
       {"cannot open as a zip archive: Not a zip archive"}},
      {"TruncatedZip",
       [](const auto& f) {
         dahlquist_plus(f, [](ZipBuilder&) {});
         const auto bytes = testing::read_text(f);
         testing::write_text(f, bytes.substr(0, bytes.size() / 2));
       },
       {"cannot open as a zip archive"}},
      {"MissingModelDescription",
       [](const auto& f) {
         ZipBuilder zip(f);
         zip.file_from("binaries/linux64/dahlquist.so", DAHLQUIST_BINARY);
         zip.close();
       },
       {"no modelDescription.xml at the root of the archive"}},
      // tinyxml2 reports the line where the element with the wrong end tag starts.
      {"MalformedModelDescription", [](const auto& f) { with_description(f, kMalformed); },
       {"modelDescription.xml:" + std::to_string(line_of(kMalformed, "<ModelVariables>")) +
        ": malformed XML: XML_ERROR_MISMATCHED_ELEMENT"}},
      {"DoctypeInModelDescription",
       [](const auto& f) {
         with_description(f, replaced(dahlquist_xml(), "<fmiModelDescription",
                                      "<!DOCTYPE lol [<!ENTITY lol \"lol\">]>\n<fmiModelDescription"));
       },
       {"modelDescription.xml:2: DOCTYPE declarations are not allowed"}},
      {"Fmi1", [](const auto& f) { with_description(f, replaced(dahlquist_xml(), "fmiVersion=\"2.0\"", "fmiVersion=\"1.0\"")); },
       {"fmiVersion=\"1.0\": FMI 1.0 is not supported"}},
      {"Fmi3", [](const auto& f) { with_description(f, replaced(dahlquist_xml(), "fmiVersion=\"2.0\"", "fmiVersion=\"3.0\"")); },
       {"fmiVersion=\"3.0\": FMI 3.0 is not supported"}},
      {"ModelExchangeOnly",
       [](const auto& f) {
         with_description(f, replaced(dahlquist_xml(),
                                      "<CoSimulation modelIdentifier=\"dahlquist\" canHandleVariableCommunicationStepSize=\"true\"/>",
                                      "<ModelExchange modelIdentifier=\"dahlquist\"/>"));
       },
       {"no <CoSimulation> element: the FMU does not support co-simulation (it is Model Exchange only)"}},
      {"MissingLinux64Binary",
       [](const auto& f) {
         ZipBuilder zip(f);
         zip.file("modelDescription.xml", dahlquist_xml());
         zip.file("binaries/win64/dahlquist.dll", "MZ");
         zip.close();
       },
       {"no binary for linux64 (binaries/linux64/dahlquist.so is missing; the archive has binaries for: win64)"}},
      {"BinaryThatIsNotALibrary",
       [](const auto& f) {
         ZipBuilder zip(f);
         zip.file("modelDescription.xml", dahlquist_xml());
         zip.file("binaries/linux64/dahlquist.so", "not an ELF file");
         zip.close();
       },
       {"cannot load ", "binaries/linux64/dahlquist.so"}},
      {"MissingSymbol", [](const auto& f) { testing::write_fmu(f, dahlquist_xml(), DAHLQUIST_NO_DO_STEP_BINARY, "dahlquist"); },
       {"binaries/linux64/dahlquist.so does not export the FMI 2.0 function fmi2DoStep"}},
      {"GuidMismatch",
       [](const auto& f) {
         with_description(f, replaced(dahlquist_xml(), "guid=\"{5f0c8a4e-2b1d-4c7e-9a01-d4a1c0151001}\"",
                                      "guid=\"{00000000-0000-0000-0000-000000000000}\""));
       },
       {"fmi2Instantiate returned NULL for instance \"dahlquist\"", "GUID mismatch",
        "\"GUID mismatch: the binary is {5f0c8a4e-2b1d-4c7e-9a01-d4a1c0151001}, the modelDescription.xml says "
        "{00000000-0000-0000-0000-000000000000}\""},
       true},
  };
  return all;
}

void PrintTo(const Refusal& refusal, std::ostream* out) { *out << refusal.name; }

class LoadRefusal : public ::testing::TestWithParam<Refusal> {};

TEST_P(LoadRefusal, ThroughTheApi) {
  const Refusal& refusal = GetParam();
  ScratchDir work("refusal");
  ScratchDir temp("refusal-tmp");
  const auto file = work.path() / "hostile.fmu";
  refusal.make(file);
  LoadOptions options;
  options.temp_parent = temp.path();
  const auto message = testing::error_message<LoadError>([&] {
    const auto fmu = Fmu::load(file, options);
    Instance instance(fmu, fmu->co_simulation().model_identifier);
  });
  EXPECT_TRUE(message.starts_with(file.string() + ": ")) << message;
  for (const auto& fragment : refusal.fragments) EXPECT_NE(message.find(fragment), std::string::npos) << message << "\nlacks: " << fragment;
  EXPECT_TRUE(temp.empty()) << "left behind:\n" << temp.listing();
  EXPECT_FALSE(std::filesystem::exists("/tmp/dualcap-evil.txt"));
}

TEST_P(LoadRefusal, ThroughTheCommandLine) {
  const Refusal& refusal = GetParam();
  ScratchDir work("refusal");
  ScratchDir temp("refusal-tmp");
  const auto file = work.path() / "hostile.fmu";
  refusal.make(file);
  const std::string command = refusal.needs_instance ? "simulate" : "info";
  const auto result = testing::run_dualcap({command, file.string()}, temp.path(), work.path());
  EXPECT_EQ(result.exit_code, 1) << result.err;
  // One error message, on the last line; before it only what the FMU itself logged, if anything.
  std::istringstream err(result.err);
  std::vector<std::string> lines;
  for (std::string line; std::getline(err, line);) lines.push_back(line);
  ASSERT_FALSE(lines.empty());
  EXPECT_TRUE(lines.back().starts_with("dualcap " + command + ": error: " + file.string() + ": ")) << result.err;
  for (std::size_t i = 0; i + 1 < lines.size(); ++i) EXPECT_TRUE(lines[i].starts_with("dualcap: [error] ")) << result.err;
  for (const auto& fragment : refusal.fragments) EXPECT_NE(result.err.find(fragment), std::string::npos) << result.err << "\nlacks: " << fragment;
  EXPECT_TRUE(result.out.empty()) << result.out;
  EXPECT_TRUE(temp.empty()) << "left behind:\n" << temp.listing();
}

INSTANTIATE_TEST_SUITE_P(Master, LoadRefusal, ::testing::ValuesIn(refusals()),
                         [](const ::testing::TestParamInfo<Refusal>& info) { return std::string(info.param.name); });

TEST(LoadRefusal, AMissingFileIsNamed) {
  ScratchDir work("refusal");
  ScratchDir temp("refusal-tmp");
  const auto result = testing::run_dualcap({"info", (work.path() / "nowhere.fmu").string()}, temp.path(), work.path());
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find("nowhere.fmu: no such file"), std::string::npos) << result.err;
  EXPECT_TRUE(temp.empty());
}

}  // namespace
}  // namespace dualcap::master
