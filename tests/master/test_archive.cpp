// Unpacking untrusted zip archives: names that escape, links, lying or excessive sizes.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <string>

#include "dualcap/master/errors.hpp"
#include "dualcap/master/fmi/archive.hpp"
#include "support/expect_error.hpp"
#include "support/scratch_dir.hpp"
#include "support/zip_builder.hpp"

namespace dualcap::master {
namespace {

using testing::contains_all;
using testing::error_message;
using testing::ScratchDir;
using testing::ZipBuilder;

TEST(EntryName, SafeNamesPass) {
  EXPECT_FALSE(unsafe_entry_name("modelDescription.xml"));
  EXPECT_FALSE(unsafe_entry_name("binaries/linux64/m.so"));
  EXPECT_FALSE(unsafe_entry_name("resources/"));
  EXPECT_FALSE(unsafe_entry_name("a/./b..c/..d"));  // ".." only as a whole component
}

TEST(EntryName, UnsafeNamesAreRefusedWithTheReason) {
  EXPECT_EQ(unsafe_entry_name("../x"), "contains a \"..\" component");
  EXPECT_EQ(unsafe_entry_name("a/../../x"), "contains a \"..\" component");
  EXPECT_EQ(unsafe_entry_name("a/.."), "contains a \"..\" component");
  EXPECT_EQ(unsafe_entry_name("/etc/passwd"), "is an absolute path");
  EXPECT_EQ(unsafe_entry_name("a\\..\\x"), "contains a backslash");
  EXPECT_EQ(unsafe_entry_name("C:x"), "starts with a drive letter");
  EXPECT_EQ(unsafe_entry_name("c:/x"), "starts with a drive letter");
  EXPECT_EQ(unsafe_entry_name(""), "has an empty name");
  EXPECT_EQ(unsafe_entry_name("./"), "names no file");
  EXPECT_EQ(unsafe_entry_name(std::string_view("a\0b", 3)), "contains a NUL character");
}

TEST(Archive, ExtractsFilesAndDirectoriesPrivately) {
  ScratchDir scratch("archive");
  const auto zip = scratch.path() / "ok.zip";
  ZipBuilder(zip).file("a.txt", "alpha").directory("d/").file("d/e/b.txt", std::string(100000, 'b')).close();
  const auto target = scratch.path() / "out";
  std::filesystem::create_directory(target);
  extract_archive(zip, target);
  EXPECT_EQ(testing::read_text(target / "a.txt"), "alpha");
  EXPECT_EQ(testing::read_text(target / "d/e/b.txt"), std::string(100000, 'b'));
  struct stat info {};
  ASSERT_EQ(stat((target / "a.txt").c_str(), &info), 0);
  EXPECT_EQ(info.st_mode & 0777, 0600u);
}

// Refused before anything is written.
void expect_refused(const ScratchDir& scratch, const std::filesystem::path& zip, const ArchiveLimits& limits,
                    std::initializer_list<std::string_view> parts) {
  const auto target = scratch.path() / "out";
  std::filesystem::create_directory(target);
  const auto message = error_message<LoadError>([&] { extract_archive(zip, target, limits); });
  EXPECT_TRUE(contains_all(message, parts));
  EXPECT_TRUE(std::filesystem::is_empty(target)) << "left behind after refusing " << zip;
  std::filesystem::remove_all(target);
}

TEST(Archive, RefusesEntriesThatWouldLeaveTheDirectory) {
  ScratchDir scratch("archive");
  struct Case {
    const char* name;
    const char* reason;
  };
  for (const Case c : {Case{"../evil.txt", "contains a \"..\" component"}, Case{"/tmp/evil.txt", "is an absolute path"},
                       Case{"a\\..\\..\\evil.txt", "contains a backslash"}, Case{"C:evil.txt", "starts with a drive letter"}}) {
    const auto zip = scratch.path() / "hostile.zip";
    ZipBuilder(zip).file("fine.txt", "x").file(c.name, "evil").close();
    expect_refused(scratch, zip, {}, {"refusing archive entry \"", c.name, c.reason});
  }
  EXPECT_FALSE(std::filesystem::exists(scratch.path().parent_path() / "evil.txt"));
}

TEST(Archive, RefusesSymbolicLinks) {
  ScratchDir scratch("archive");
  const auto zip = scratch.path() / "link.zip";
  ZipBuilder(zip).file("a.txt", "x").symlink("resources/passwd", "/etc/passwd").close();
  expect_refused(scratch, zip, {}, {"refusing archive entry \"resources/passwd\": it is a symbolic link"});
}

TEST(Archive, RefusesMoreEntriesOrBytesThanTheLimits) {
  ScratchDir scratch("archive");
  const auto zip = scratch.path() / "big.zip";
  ZipBuilder(zip).file("a.bin", std::string(3000, 'a')).file("b.bin", std::string(3000, 'b')).close();
  ArchiveLimits limits;
  limits.max_entries = 1;
  expect_refused(scratch, zip, limits, {"the archive has 2 entries, more than the limit of 1"});
  limits = {};
  limits.max_entry_size = 2000;
  expect_refused(scratch, zip, limits, {"\"a.bin\": it declares 3000 bytes, more than the limit of 2000 bytes per entry"});
  limits = {};
  limits.max_total_size = 5000;
  expect_refused(scratch, zip, limits, {"\"b.bin\": it brings the archive to 6000 bytes, more than the limit of 5000"});
  limits = {};
  limits.max_depth = 2;
  const auto deep = scratch.path() / "deep.zip";
  ZipBuilder(deep).file("a/b/c.txt", "x").close();
  expect_refused(scratch, deep, limits, {"\"a/b/c.txt\": it is nested 3 levels deep, more than the limit of 2"});
}

TEST(Archive, RefusesAnEntryWhoseDeclaredSizeIsAboveTheDefaultLimit) {
  ScratchDir scratch("archive");
  const auto zip = scratch.path() / "bomb.zip";
  ZipBuilder(zip).file("big.bin", std::string(1000, 'z')).close();
  testing::patch_declared_size(zip, "big.bin", 600u << 20);
  expect_refused(scratch, zip, {}, {"\"big.bin\": it declares 629145600 bytes, more than the limit of 536870912"});
}

TEST(Archive, RefusesDataThatDoesNotMatchTheDeclaredSize) {
  ScratchDir scratch("archive");
  const auto zip = scratch.path() / "liar.zip";
  ZipBuilder(zip).file("small.bin", std::string(5000, 'z')).close();
  testing::patch_declared_size(zip, "small.bin", 100);
  const auto target = scratch.path() / "out";
  std::filesystem::create_directory(target);
  const auto message = error_message<LoadError>([&] { extract_archive(zip, target); });
  EXPECT_TRUE(contains_all(message, {"\"small.bin\""}));
}

TEST(Archive, RefusesWhatIsNotAZipArchive) {
  ScratchDir scratch("archive");
  const auto garbage = scratch.path() / "garbage.fmu";
  testing::write_text(garbage, std::string(4096, '\x5a'));
  expect_refused(scratch, garbage, {}, {"garbage.fmu: cannot open as a zip archive"});
  const auto truncated = scratch.path() / "truncated.fmu";
  ZipBuilder(truncated).file("a.txt", std::string(5000, 'a')).close();
  const auto bytes = testing::read_text(truncated);
  testing::write_text(truncated, bytes.substr(0, bytes.size() - 30));
  expect_refused(scratch, truncated, {}, {"truncated.fmu: cannot open as a zip archive"});
  expect_refused(scratch, scratch.path() / "missing.fmu", {}, {"missing.fmu: no such file"});
}

}  // namespace
}  // namespace dualcap::master
