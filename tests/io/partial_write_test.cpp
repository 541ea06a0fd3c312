// Every file hrt writes goes to a temporary name and is renamed into place (io/atomic_write):
// into a read-only folder or onto a full disk, a write fails with a message naming the file and
// the reason, the previous file keeps its contents, and no temporary file is left behind.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>

#include "hrt/convert.hpp"
#include "hrt/load.hpp"
#include "hrt/atomic_write.hpp"
#include "io/io_test_helpers.hpp"
#include "io/restricted_child.hpp"

namespace hrt::testing {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> namesIn(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// A destination folder holding one previous output file; readable by everyone so that an
// unprivileged child can reach it.
struct Destination {
  TempDir dir;
  fs::path folder = dir.path() / "out";
  explicit Destination(const std::string& previous) {
    fs::permissions(dir.path(), fs::perms(0755));
    writeFile(folder / "old.bin", "previous contents");
    writeFile(folder / previous, "previous contents");
  }
  void makeReadOnly() const { fs::permissions(folder, fs::perms(0555)); }
  std::string operator/(const std::string& name) const { return (folder / name).string(); }
  ~Destination() {
    std::error_code ec;
    fs::permissions(folder, fs::perms(0755), ec);   // so TempDir can remove it
  }
};

// Writes in a restricted child; returns what the child printed (the error), expecting failure.
std::string failingWrite(Restriction r, const std::function<Status()>& write) {
  const ChildOutcome child = runRestricted(r, [&] {
    Status s = write();
    if (s) return 0;
    std::fputs(s.error().toString().c_str(), stderr);
    return 1;
  });
  EXPECT_TRUE(child.started) << child.output;
  EXPECT_EQ(child.exitCode, 1) << "the write did not fail: " << child.output;
  return child.output;
}

TEST(PartialWrites, AtomicWriteIntoAReadOnlyFolder) {
  Destination dest("frame.png");
  dest.makeReadOnly();
  const std::string path = dest / "frame.png";
  const std::string error = failingWrite(Restriction::ReadOnlyDir, [&] { return writeFileAtomically(path, "new"); });
  EXPECT_NE(error.find(path + ": cannot create temporary file"), std::string::npos) << error;
  EXPECT_NE(error.find("Permission denied"), std::string::npos) << error;
  EXPECT_EQ(readFile(path), "previous contents");
  EXPECT_EQ(namesIn(dest.folder), (std::vector<std::string>{"frame.png", "old.bin"}));
}

TEST(PartialWrites, AtomicWriteOntoAFullDisk) {
  Destination dest("anim.gif");
  const std::string path = dest / "anim.gif";
  const std::string error =
      failingWrite(Restriction::FullDisk, [&] { return writeFileAtomically(path, std::string(50000, 'g')); });
  EXPECT_NE(error.find(path + ": cannot write: File too large"), std::string::npos) << error;
  EXPECT_EQ(readFile(path), "previous contents");
  EXPECT_EQ(namesIn(dest.folder), (std::vector<std::string>{"anim.gif", "old.bin"}));
}

TEST(PartialWrites, CompiledProjectIntoAReadOnlyFolderAndOntoAFullDisk) {
  // Embedding textures reads the export's PNGs in the child, which may run as nobody: it reads a
  // copy everyone can read, not the clone, which may lie in a folder only its owner can enter.
  TempDir source;
  fs::permissions(source.path(), fs::perms(0755));
  copyReadableByAll(fs::path(HRT_SOURCE_DIR) / "examples" / "demo", source.path() / "demo");
  Result<LoadedProject> loaded = loadProject((source.path() / "demo").string());
  ASSERT_TRUE(loaded) << loaded.error().toString();
  for (const Restriction r : {Restriction::ReadOnlyDir, Restriction::FullDisk}) {
    SCOPED_TRACE(r == Restriction::FullDisk ? "full disk" : "read-only folder");
    Destination dest("demo.hrt");
    if (r == Restriction::ReadOnlyDir) dest.makeReadOnly();
    const std::string path = dest / "demo.hrt";
    for (const bool embed : {false, true}) {
      ConvertOptions options;
      options.embedTextures = embed;
      const std::string error =
          failingWrite(r, [&] { return writeCompiledProject(*loaded->project, path, options); });
      EXPECT_NE(error.find(path + ": cannot "), std::string::npos) << error;
      EXPECT_NE(error.find(r == Restriction::FullDisk ? "File too large" : "Permission denied"), std::string::npos)
          << error;
      EXPECT_EQ(readFile(path), "previous contents");
      EXPECT_EQ(namesIn(dest.folder), (std::vector<std::string>{"demo.hrt", "old.bin"}));
    }
  }
}

}  // namespace
}  // namespace hrt::testing
