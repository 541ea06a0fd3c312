#include "hrt/atomic_write.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>

#include <csignal>

#include "io/io_test_helpers.hpp"

namespace hrt::io {
namespace {

using hrt::testing::readFile;
using hrt::testing::TempDir;
using hrt::testing::writeFile;

std::vector<std::string> namesIn(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    names.push_back(e.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

TEST(IoAtomicWrite, CreatesAndReplaces) {
  TempDir dir;
  const std::string path = dir / "out.png";
  ASSERT_TRUE(writeFileAtomically(path, "first"));
  EXPECT_EQ(readFile(path), "first");
  ASSERT_TRUE(writeFileAtomically(path, std::string("sec\0nd", 6)));
  EXPECT_EQ(readFile(path), std::string("sec\0nd", 6));
  ASSERT_TRUE(writeFileAtomically(path, ""));
  EXPECT_EQ(readFile(path), "");
  EXPECT_EQ(namesIn(dir.path()), std::vector<std::string>{"out.png"});  // no temporaries left
  // Permissions are those of any new file (0666 minus the umask), not a temp file's 0600.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  struct stat st {};
  ASSERT_EQ(::stat(path.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0666 & ~mask);
}

// Tests may run as root, for whom a chmod'ed read-only folder does not block writes, so the
// failures below are ones root gets too: a folder that does not exist, procfs (which refuses
// new files to everyone), a target that is a folder (the rename fails after the data was
// written), and a file-size limit (the write itself fails half-way).

TEST(IoAtomicWrite, MissingFolderFailsCleanly) {
  TempDir dir;
  const std::string path = dir / "no/such/folder/out.png";
  Status s = writeFileAtomically(path, "data");
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().where.file, path);
  EXPECT_NE(s.error().message.find("No such file or directory"), std::string::npos)
      << s.error().message;
  EXPECT_TRUE(namesIn(dir.path()).empty());
}

TEST(IoAtomicWrite, ProcFsFailsCleanly) {
  Status s = writeFileAtomically("/proc/hrt-test-output.png", "data");
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().where.file, "/proc/hrt-test-output.png");
  EXPECT_FALSE(std::filesystem::exists("/proc/hrt-test-output.png"));
}

TEST(IoAtomicWrite, FailedRenameKeepsTheOldFileAndLeavesNoTemporary) {
  TempDir dir;
  writeFile(dir.path() / "target/old.txt", "old contents");
  Status s = writeFileAtomically(dir / "target", "new contents");
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().where.file, dir / "target");
  EXPECT_NE(s.error().message.find("cannot replace the file"), std::string::npos);
  EXPECT_EQ(namesIn(dir.path()), std::vector<std::string>{"target"});
  EXPECT_EQ(readFile(dir.path() / "target/old.txt"), "old contents");
}

TEST(IoAtomicWrite, FailedWriteKeepsTheOldFileAndLeavesNoTemporary) {
  TempDir dir;
  const std::string path = dir / "out.bin";
  writeFile(path, "old contents");
  // Ignore SIGXFSZ so that passing RLIMIT_FSIZE makes write() fail with EFBIG instead.
  struct rlimit old {};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old), 0);
  auto previousHandler = std::signal(SIGXFSZ, SIG_IGN);
  struct rlimit small = old;
  small.rlim_cur = 1000;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  Status s = writeFileAtomically(path, std::string(5000, 'n'));
  ::setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, previousHandler);
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().where.file, path);
  EXPECT_NE(s.error().message.find("cannot write: File too large"), std::string::npos)
      << s.error().message;
  EXPECT_EQ(readFile(path), "old contents");
  EXPECT_EQ(namesIn(dir.path()), std::vector<std::string>{"out.bin"});
}

}  // namespace
}  // namespace hrt::io
