// Error catalogue, .tbg (ZIP) archives (docs/errors.md): archives of the demo built in the test
// with libzip, then damaged. Messages name the archive (and the entry), the byte offset, and the
// problem.
#include <gtest/gtest.h>

#include "errors/damaged_export.hpp"

namespace hrt::testing {
namespace {

// The demo as a .tbg (deflated entries under a top-level folder, as Harmony writes them).
std::string demoArchive(const DamagedExport& e) {
  const std::string path = e.dir() / "demo.tbg";
  zipFolder(e.root(), path, "demo/", true);
  return path;
}

// Offset of the local header of the entry named `name` (its signature comes 30 bytes before the name).
int64_t localHeaderOf(const std::string& zip, const std::string& name) {
  const size_t at = zip.find("PK\x03\x04");
  for (size_t p = at; p != std::string::npos; p = zip.find("PK\x03\x04", p + 1)) {
    if (zip.compare(p + 30, name.size(), name) == 0) return static_cast<int64_t>(p);
  }
  ADD_FAILURE() << "no local header for " << name;
  return -1;
}

TEST(ErrorCatalogue, TruncatedZipNamesTheArchiveAndWhereItEnds) {
  DamagedExport e;
  const std::string path = demoArchive(e);
  const std::string bytes = readFile(path);
  for (const size_t size : {size_t{4}, size_t{100}, bytes.size() / 2, bytes.size() - 1}) {
    SCOPED_TRACE(size);
    writeFile(path, bytes.substr(0, size));
    Result<LoadedProject> loaded = loadProject(path);
    ASSERT_FALSE(loaded);
    expectAtByte(loaded.error(), path, static_cast<int64_t>(size),
                 "not a ZIP archive, or truncated: no end-of-central-directory record");
  }
}

TEST(ErrorCatalogue, CorruptZipEntryNamesEntryArchiveAndOffset) {
  DamagedExport e;
  const std::string path = demoArchive(e);
  std::string bytes = readFile(path);
  const int64_t header = localHeaderOf(bytes, "demo/skeleton.xml");
  // Flip bytes of the deflated data (after the 30-byte header and the name).
  for (size_t k = 0; k < 16; ++k) {
    bytes[static_cast<size_t>(header) + 30 + 17 + 40 + k] ^= static_cast<char>(0x5a);
  }
  writeFile(path, bytes);
  Result<LoadedProject> loaded = loadProject(path);
  ASSERT_FALSE(loaded);
  const std::string text = loaded.error().toString();
  EXPECT_EQ(loaded.error().where.file, "skeleton.xml") << text;
  EXPECT_TRUE(contains(text, "cannot read archive entry in " + path)) << text;
  EXPECT_TRUE(contains(text, "the entry starts at byte " + std::to_string(header) + " of the archive")) << text;
}

TEST(ErrorCatalogue, DamagedCentralDirectoryPointsAtItsEndRecord) {
  DamagedExport e;
  const std::string path = demoArchive(e);
  std::string bytes = readFile(path);
  const size_t end = bytes.rfind("PK\x05\x06");
  ASSERT_NE(end, std::string::npos);
  // The record's entry count no longer matches the directory.
  bytes[end + 8] = static_cast<char>(bytes[end + 8] + 3);
  bytes[end + 10] = static_cast<char>(bytes[end + 10] + 3);
  writeFile(path, bytes);
  Result<LoadedProject> loaded = loadProject(path);
  ASSERT_FALSE(loaded);
  expectAtByte(loaded.error(), path, static_cast<int64_t>(end), "damaged central directory");
}

TEST(ErrorCatalogue, ZipEntriesEscapingTheExportAreRefused) {
  TempDir dir;
  for (const char* name : {"../stage.xml", "demo/../../etc/passwd", "/etc/passwd", "\\evil.xml", "C:/x.xml",
                           "sprites/..\\..\\x.png"}) {
    SCOPED_TRACE(name);
    const std::string path = dir / "evil.tbg";
    writeZip(path, {{"stage.xml", "<stages/>"}, {name, "x"}});
    const int64_t entry = localHeaderOf(readFile(path), name);
    Result<LoadedProject> loaded = loadProject(path);
    ASSERT_FALSE(loaded);
    EXPECT_EQ(loaded.error().toString(), path + ": archive entry '" + name +
                                             "' has an absolute path or a '..' component; refused; the entry "
                                             "starts at byte " + std::to_string(entry) + " of the archive");
  }
}

TEST(ErrorCatalogue, NotAZipAtAll) {
  TempDir dir;
  const std::string path = dir / "demo.tbg";
  writeFile(path, "<stages/>");
  Result<LoadedProject> loaded = loadProject(path);
  ASSERT_FALSE(loaded);
  EXPECT_EQ(loaded.error().where.file, path);
  EXPECT_TRUE(contains(loaded.error().message, "not a ZIP archive (it starts with bytes 3c 73 74 61")) << loaded.error().message;
}

}  // namespace
}  // namespace hrt::testing
