// Error catalogue, compiled .hrt files (docs/errors.md, docs/binary-format.md): a file converted
// from the demo in the test, then damaged. Messages name the file, the byte offset, the problem.
#include <gtest/gtest.h>

#include <cstring>

#include "binary/format.hpp"
#include "errors/damaged_export.hpp"
#include "hrt/convert.hpp"

namespace hrt::testing {
namespace {

std::string convertDemo(const TempDir& dir) {
  Result<LoadedProject> loaded = loadProject(demoExport().string());
  EXPECT_TRUE(loaded) << loaded.error().toString();
  const std::string path = dir / "demo.hrt";
  Status s = writeCompiledProject(*loaded->project, path, {});
  EXPECT_TRUE(s) << s.error().toString();
  return path;
}

TEST(ErrorCatalogue, CompiledFileOfANewerMajorVersion) {
  TempDir dir;
  const std::string path = convertDemo(dir);
  std::string bytes = readFile(path);
  const uint16_t major = binary::kMajorVersion + 1;
  std::memcpy(bytes.data() + offsetof(binary::FileHeader, major), &major, sizeof major);
  writeFile(path, bytes);
  Result<LoadedProject> loaded = loadProject(path);
  ASSERT_FALSE(loaded);
  expectAtByte(loaded.error(), path, offsetof(binary::FileHeader, major),
               "format version " + std::to_string(major) + "." + std::to_string(binary::kMinorVersion) + " is not readable by this hrt, which reads version " +
                   std::to_string(binary::kMajorVersion) + ".x");
  EXPECT_TRUE(contains(loaded.error().message, "written by a newer hrt")) << loaded.error().message;
}

TEST(ErrorCatalogue, TruncatedCompiledFile) {
  TempDir dir;
  const std::string path = convertDemo(dir);
  const std::string bytes = readFile(path);
  struct Case {
    size_t size;
    int64_t offset;
    std::string problem;
  };
  for (const Case& c : {
           Case{10, 10, "file is 10 bytes, shorter than the 64-byte header"},
           Case{63, 63, "file is 63 bytes, shorter than the 64-byte header"},
           Case{bytes.size() / 2, offsetof(binary::FileHeader, fileSize),
                "header says the file is " + std::to_string(bytes.size()) + " bytes but it is " +
                    std::to_string(bytes.size() / 2) + " (truncated or padded)"},
           Case{bytes.size() - 1, offsetof(binary::FileHeader, fileSize),
                "but it is " + std::to_string(bytes.size() - 1) + " (truncated or padded)"},
       }) {
    SCOPED_TRACE(c.size);
    writeFile(path, bytes.substr(0, c.size));
    Result<LoadedProject> loaded = loadProject(path);
    ASSERT_FALSE(loaded);
    expectAtByte(loaded.error(), path, c.offset, c.problem);
  }
}

}  // namespace
}  // namespace hrt::testing
