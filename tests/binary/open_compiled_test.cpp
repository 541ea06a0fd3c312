// openCompiledProject: the runtime's loading of .hrt files from a path, from bytes and through a
// caller's reader; exports refused with a message that says where they go; hostile readers.
#include <gtest/gtest.h>

#include <limits>

#include "hrt/convert.hpp"
#include "hrt/load.hpp"
#include "hrt/open.hpp"
#include "hrt/textures.hpp"
#include "io/io_test_helpers.hpp"
#include "support/scripted_reader.hpp"

namespace hrt {
namespace {

using testing::TempDir;

const std::string kDemo = std::string(HRT_SOURCE_DIR) + "/examples/demo";

std::span<const std::byte> bytesOf(const std::string& s) { return std::as_bytes(std::span<const char>(s)); }

// The demo compiled (embedded textures: the bytes alone are the whole project).
std::string compiledDemo(const TempDir& dir) {
  Result<LoadedProject> loaded = loadProject(kDemo);
  EXPECT_TRUE(loaded) << loaded.error().toString();
  ConvertOptions options;
  options.embedTextures = true;
  const std::string out = dir / "demo.hrt";
  EXPECT_TRUE(writeCompiledProject(*loaded->project, out, options));
  return testing::readFile(out);
}

using testing::ScriptedReader;

TEST(OpenCompiled, FromPathBytesAndReaderAlike) {
  TempDir dir;
  const std::string bytes = compiledDemo(dir);
  Result<LoadedProject> fromPath = openCompiledProject(dir / "demo.hrt");
  ASSERT_TRUE(fromPath) << fromPath.error().toString();
  Result<LoadedProject> fromBytes = openCompiledProject(bytesOf(bytes), "demo.hrt");
  ASSERT_TRUE(fromBytes) << fromBytes.error().toString();
  ScriptedReader reader(bytes, bytes.size());
  Result<LoadedProject> fromReader = openCompiledProject(reader, "demo.hrt");
  ASSERT_TRUE(fromReader) << fromReader.error().toString();
  EXPECT_EQ(reader.outOfRange, 0);
  EXPECT_LE(reader.largest, 1u << 20);
  for (const auto* p : {&*fromBytes, &*fromReader}) {
    ASSERT_EQ(p->project->clips.size(), fromPath->project->clips.size());
    EXPECT_EQ(p->project->strings, fromPath->project->strings);
    EXPECT_TRUE(p->project->origin.empty());   // nothing to read beside bytes
  }
  Result<SheetPixels> pixels = loadSheetPixels(*fromBytes->project, 0);
  EXPECT_TRUE(pixels) << pixels.error().toString();
}

TEST(OpenCompiled, BytesAreCopied) {
  TempDir dir;
  std::string bytes = compiledDemo(dir);
  Result<LoadedProject> loaded = openCompiledProject(bytesOf(bytes), "demo.hrt");
  ASSERT_TRUE(loaded);
  const std::string strings(loaded->project->strings);
  std::fill(bytes.begin(), bytes.end(), '\0');
  EXPECT_EQ(loaded->project->strings, strings);
}

TEST(OpenCompiled, ExportsAreRefusedNamingTheImporter) {
  TempDir dir;
  Result<LoadedProject> folder = openCompiledProject(kDemo);
  ASSERT_FALSE(folder);
  EXPECT_EQ(folder.error().where.file, kDemo);
  EXPECT_NE(folder.error().message.find("export folder"), std::string::npos) << folder.error().message;
  EXPECT_NE(folder.error().message.find("hrt::loadProject"), std::string::npos);
  EXPECT_NE(folder.error().message.find("hrt convert"), std::string::npos);
  const std::string tbg = dir / "demo.tbg";
  testing::zipFolder(kDemo, tbg, "", true);
  Result<LoadedProject> archive = openCompiledProject(tbg);
  ASSERT_FALSE(archive);
  EXPECT_NE(archive.error().message.find("archive"), std::string::npos) << archive.error().message;
  const std::string zipBytes = testing::readFile(tbg);
  Result<LoadedProject> inMemory = openCompiledProject(bytesOf(zipBytes), "demo.tbg");
  ASSERT_FALSE(inMemory);
  EXPECT_EQ(inMemory.error().where.file, "demo.tbg");
  EXPECT_NE(inMemory.error().message.find("hrt::loadProject"), std::string::npos);
}

TEST(OpenCompiled, HostileBytesAreErrorsNamingTheInput) {
  TempDir dir;
  const std::string bytes = compiledDemo(dir);
  Result<LoadedProject> empty = openCompiledProject(std::span<const std::byte>(), "empty.hrt");
  ASSERT_FALSE(empty);
  EXPECT_EQ(empty.error().toString().rfind("empty.hrt at byte 0:", 0), 0u) << empty.error().toString();
  for (size_t cut : {size_t{1}, size_t{8}, size_t{63}, bytes.size() / 2, bytes.size() - 1}) {
    Result<LoadedProject> r = openCompiledProject(bytesOf(bytes).first(cut), "cut.hrt");
    ASSERT_FALSE(r) << cut;
    EXPECT_EQ(r.error().where.file, "cut.hrt");
    EXPECT_GE(r.error().where.offset, 0) << r.error().toString();
  }
  LoadOptions small;
  small.limits.maxTotalBytes = bytes.size() - 1;
  Result<LoadedProject> limited = openCompiledProject(bytesOf(bytes), "big.hrt", small);
  ASSERT_FALSE(limited);
  EXPECT_NE(limited.error().message.find("exceeds the limit"), std::string::npos);
}

TEST(OpenCompiled, HostileReadersAreErrorsNotCrashes) {
  TempDir dir;
  const std::string bytes = compiledDemo(dir);
  {  // a read that fails midway: the reader's message, the input and the offset
    ScriptedReader reader(bytes, bytes.size());
    reader.failAt = bytes.size() / 2;
    Result<LoadedProject> r = openCompiledProject(reader, "failing.hrt");
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().where.file, "failing.hrt");
    EXPECT_GE(r.error().where.offset, 0);
    EXPECT_NE(r.error().message.find("disk on fire"), std::string::npos) << r.error().message;
  }
  {  // a size larger than the bytes
    ScriptedReader reader(bytes, bytes.size() + 4096);
    Result<LoadedProject> r = openCompiledProject(reader, "longer.hrt");
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("no such bytes"), std::string::npos) << r.error().message;
  }
  {  // a size smaller than the bytes: what is read is a truncated file
    ScriptedReader reader(bytes, bytes.size() - 16);
    Result<LoadedProject> r = openCompiledProject(reader, "shorter.hrt");
    ASSERT_FALSE(r);
    EXPECT_EQ(reader.outOfRange, 0);
  }
  {  // a size beyond every limit: refused before reading it or allocating for it
    ScriptedReader reader(bytes, std::numeric_limits<uint64_t>::max());
    Result<LoadedProject> r = openCompiledProject(reader, "huge.hrt");
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("exceeds the limit"), std::string::npos) << r.error().message;
    EXPECT_LE(reader.reads, 1);
  }
  {  // nothing at all
    ScriptedReader reader("", 0);
    EXPECT_FALSE(openCompiledProject(reader, "none.hrt"));
  }
}

}  // namespace
}  // namespace hrt
