// AtomicFile: a result file appears whole or not at all. The target keeps its old
// bytes until commit(); an abandoned file (an exception, a refused run) leaves no temporary
// behind, and neither does a signal; an output that names an input is refused.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "dualcap/master/io/atomic_file.hpp"
#include "support/scratch_dir.hpp"

namespace dualcap::master {
namespace {

using testing::read_text;
using testing::ScratchDir;
using testing::write_text;

TEST(AtomicFile, TheTargetKeepsItsBytesUntilCommit) {
  ScratchDir dir("atomic");
  const auto target = dir.path() / "keep.csv";
  write_text(target, "old content\n");
  {
    AtomicFile file(target);
    file.write("new content\n");
    EXPECT_EQ(read_text(target), "old content\n");
    file.commit();
    EXPECT_TRUE(file.committed());
  }
  EXPECT_EQ(read_text(target), "new content\n");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()), {}), 1) << dir.listing();
}

TEST(AtomicFile, AnAbandonedFileLeavesTheTargetAndNoTemporary) {
  ScratchDir dir("atomic");
  const auto target = dir.path() / "keep.csv";
  write_text(target, "precious\n");
  try {
    AtomicFile file(target);
    file.write("half a row,");
    throw std::runtime_error("the run failed");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(read_text(target), "precious\n");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()), {}), 1) << dir.listing();
}

TEST(AtomicFile, ANewFileAppearsOnlyOnCommitWithTheUsualMode) {
  ScratchDir dir("atomic");
  const auto target = dir.path() / "new.json";
  {
    AtomicFile file(target);
    file.write("{}\n");
    EXPECT_FALSE(std::filesystem::exists(target));
    file.commit();
  }
  EXPECT_EQ(read_text(target), "{}\n");
  struct stat info {};
  ASSERT_EQ(stat(target.c_str(), &info), 0);
  const mode_t mask = umask(022);
  umask(mask);
  EXPECT_EQ(info.st_mode & 0777, 0666 & ~mask);  // as fopen would make it, not mkstemp's 0600
}

TEST(AtomicFile, ADirectoryOrAMissingFolderIsRefusedNamingTheTarget) {
  ScratchDir dir("atomic");
  EXPECT_THROW(AtomicFile{dir.path()}, std::runtime_error);
  try {
    AtomicFile file(dir.path() / "missing" / "out.csv");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("missing/out.csv"), std::string::npos) << e.what();
  }
}

TEST(AtomicFile, WriteFileAtomicallyReplacesTheWholeFile) {
  ScratchDir dir("atomic");
  const auto target = dir.path() / "sweep.json";
  write_text(target, "a much longer old content than the new one\n");
  write_file_atomically(target, "short\n");
  EXPECT_EQ(read_text(target), "short\n");
}

// A signal while the file is being written: the temporary goes, the target stays as it was.
void expect_temporary_removed_on(int signal_number) {
  ScratchDir dir("atomic-signal");
  const auto target = dir.path() / "keep.csv";
  write_text(target, "precious\n");
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    AtomicFile file(target);
    file.write("time,x\n0,");
    std::fflush(file.stream());
    raise(signal_number);
    _exit(99);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(WTERMSIG(status), signal_number);
  EXPECT_EQ(read_text(target), "precious\n");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()), {}), 1) << dir.listing();
}

TEST(AtomicFile, ItsTemporaryIsRemovedOnSigint) { expect_temporary_removed_on(SIGINT); }
TEST(AtomicFile, ItsTemporaryIsRemovedOnSigterm) { expect_temporary_removed_on(SIGTERM); }
TEST(AtomicFile, ItsTemporaryIsRemovedOnSighup) { expect_temporary_removed_on(SIGHUP); }
TEST(AtomicFile, ItsTemporaryIsRemovedOnSigpipe) { expect_temporary_removed_on(SIGPIPE); }

TEST(AtomicFile, AnOutputNamingAnInputIsRefused) {
  ScratchDir dir("atomic");
  const auto input = dir.path() / "in.csv";
  write_text(input, "time,u\n0,1\n");
  EXPECT_THROW(refuse_output_naming_input(input, {input}, "--output"), std::invalid_argument);
  // Another spelling of the same file, and a link to it.
  EXPECT_THROW(refuse_output_naming_input(dir.path() / "." / "in.csv", {input}, "--output"), std::invalid_argument);
  std::filesystem::create_symlink(input, dir.path() / "link.csv");
  EXPECT_THROW(refuse_output_naming_input(dir.path() / "link.csv", {input}, "--output"), std::invalid_argument);
  EXPECT_NO_THROW(refuse_output_naming_input(dir.path() / "out.csv", {input, ""}, "--output"));
  try {
    refuse_output_naming_input(input, {input}, "--output");
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--output " + input.string() + " is the input"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace dualcap::master
