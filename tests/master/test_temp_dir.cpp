// The private temporary directory: mode 0700, removed by RAII, on exceptions, and on SIGINT /
// SIGTERM / SIGHUP / SIGPIPE (in a forked child that dies by the signal, as a Ctrl-C'd dualcap would).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <stdexcept>

#include "dualcap/master/fmi/temp_dir.hpp"
#include "support/scratch_dir.hpp"

namespace dualcap::master {
namespace {

using testing::ScratchDir;

void fill(const std::filesystem::path& root, int depth) {
  auto dir = root;
  for (int level = 0; level < depth; ++level) {
    dir /= "level" + std::to_string(level);
    std::filesystem::create_directory(dir);
    for (int file = 0; file < 40; ++file) std::ofstream(dir / ("file" + std::to_string(file))) << "data";
  }
}

TEST(TempDir, IsPrivateAndRemovedWithItsContents) {
  ScratchDir parent("tempdir");
  std::filesystem::path path;
  {
    TempDir dir("unit-", parent.path());
    path = dir.path();
    EXPECT_EQ(path.parent_path(), parent.path());
    EXPECT_TRUE(path.filename().string().starts_with("unit-"));
    struct stat info {};
    ASSERT_EQ(stat(path.c_str(), &info), 0);
    EXPECT_TRUE(S_ISDIR(info.st_mode));
    EXPECT_EQ(info.st_mode & 0777, 0700u);
    fill(path, 5);
  }
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_TRUE(parent.empty()) << parent.listing();
}

TEST(TempDir, IsRemovedWhenAnExceptionUnwinds) {
  ScratchDir parent("tempdir");
  try {
    TempDir dir("unit-", parent.path());
    fill(dir.path(), 2);
    throw std::runtime_error("failure while unpacking");
  } catch (const std::runtime_error&) {
  }
  EXPECT_TRUE(parent.empty()) << parent.listing();
}

TEST(TempDir, ReportsAParentThatCannotHoldIt) {
  ScratchDir parent("tempdir");
  try {
    TempDir dir("unit-", parent.path() / "does-not-exist");
    FAIL() << "created a directory in a missing parent";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot create a temporary directory in"), std::string::npos) << e.what();
  }
}

// A child makes a TempDir with nested content, then gets `signal_number`: the tree must be gone
// and the child must have died by that signal (the handler re-raises).
void expect_removed_on(int signal_number) {
  ScratchDir parent("tempdir-signal");
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    {
      TempDir dir("unit-", parent.path());
      fill(dir.path(), 6);
      raise(signal_number);
    }
    _exit(99);  // not reached when the signal ends the process
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status)) << "exit status " << WEXITSTATUS(status);
  EXPECT_EQ(WTERMSIG(status), signal_number);
  EXPECT_TRUE(parent.empty()) << parent.listing();
}

TEST(TempDir, IsRemovedOnSigterm) { expect_removed_on(SIGTERM); }
TEST(TempDir, IsRemovedOnSigint) { expect_removed_on(SIGINT); }
// A closed terminal (SIGHUP) and a closed reader (SIGPIPE) clean up as well.
TEST(TempDir, IsRemovedOnSighup) { expect_removed_on(SIGHUP); }
TEST(TempDir, IsRemovedOnSigpipe) { expect_removed_on(SIGPIPE); }

TEST(TempDir, ManyAtOnceAreAllRemovedOnASignal) {
  ScratchDir parent("tempdir-signal");
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    std::vector<std::unique_ptr<TempDir>> dirs;
    for (int i = 0; i < 20; ++i) {
      dirs.push_back(std::make_unique<TempDir>("unit-", parent.path()));
      fill(dirs.back()->path(), 2);
    }
    dirs.erase(dirs.begin() + 5);  // a freed slot in the middle
    dirs.push_back(std::make_unique<TempDir>("unit-", parent.path()));
    raise(SIGTERM);
    _exit(99);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_TRUE(parent.empty()) << parent.listing();
}

}  // namespace
}  // namespace dualcap::master
