// loadProject from bytes and through a reader: .tbg and .hrt told apart by content, the archive's
// sheets kept in the project, hostile inputs and readers as errors naming the input.
#include <gtest/gtest.h>

#include <limits>

#include "hrt/convert.hpp"
#include "hrt/load.hpp"
#include "hrt/textures.hpp"
#include "io/io_test_helpers.hpp"
#include "support/scripted_reader.hpp"

namespace hrt {
namespace {

using testing::TempDir;

const std::string kDemo = std::string(HRT_SOURCE_DIR) + "/examples/demo";
const std::string kLooseDemo = std::string(HRT_SOURCE_DIR) + "/examples/demo_loose.tbg";

std::span<const std::byte> bytesOf(const std::string& s) { return std::as_bytes(std::span<const char>(s)); }

std::string demoArchive(const TempDir& dir) {
  const std::string tbg = dir / "demo.tbg";
  testing::zipFolder(kDemo, tbg, "Demo/", true);
  return testing::readFile(tbg);
}

using testing::ScriptedReader;

void expectSameSheetPixels(const Project& a, const Project& b) {
  ASSERT_EQ(a.sheets.size(), b.sheets.size());
  for (Index s = 0; s < a.sheets.size(); ++s) {
    Result<SheetPixels> pa = loadSheetPixels(a, s), pb = loadSheetPixels(b, s);
    ASSERT_TRUE(pa && pb) << (pa ? pb.error().toString() : pa.error().toString());
    EXPECT_EQ(pa->width, pb->width);
    EXPECT_EQ(pa->height, pb->height);
    EXPECT_EQ(pa->rgba, pb->rgba) << "sheet " << s;
  }
}

TEST(LoadFromMemory, ArchiveBytesLoadAsTheArchiveDoesWithTheirSheetsKept) {
  TempDir dir;
  const std::string zip = demoArchive(dir);
  Result<LoadedProject> fromFile = loadProject(dir / "demo.tbg");
  ASSERT_TRUE(fromFile) << fromFile.error().toString();
  Result<LoadedProject> fromBytes = loadProject(bytesOf(zip), "any-name.bin");   // told by content
  ASSERT_TRUE(fromBytes) << fromBytes.error().toString();
  EXPECT_EQ(fromBytes->project->clips.size(), fromFile->project->clips.size());
  EXPECT_TRUE(fromBytes->project->origin.empty());
  for (const Sheet& s : fromBytes->project->sheets) EXPECT_GT(s.image.count, 0u);
  expectSameSheetPixels(*fromFile->project, *fromBytes->project);
  Result<std::string> sound = readExportFile(*fromBytes->project, "audio/hop.wav");
  ASSERT_FALSE(sound);
  EXPECT_NE(sound.error().message.find("no export"), std::string::npos) << sound.error().message;
}

TEST(LoadFromMemory, LooseSpriteArchivesAssembleTheirSheets) {
  const std::string zip = testing::readFile(kLooseDemo);
  Result<LoadedProject> fromBytes = loadProject(bytesOf(zip), "demo_loose.tbg");
  ASSERT_TRUE(fromBytes) << fromBytes.error().toString();
  Result<LoadedProject> fromFile = loadProject(kLooseDemo);
  ASSERT_TRUE(fromFile);
  ASSERT_EQ(fromBytes->project->sheets.size(), fromFile->project->sheets.size());
  for (Index s = 0; s < fromBytes->project->sheets.size(); ++s) {
    Result<SheetPixels> p = loadSheetPixels(*fromBytes->project, s);
    ASSERT_TRUE(p) << p.error().toString();
    EXPECT_EQ(p->width, fromFile->project->sheets[s].width);
  }
}

TEST(LoadFromMemory, CompiledBytesAndReadersOpenToo) {
  TempDir dir;
  Result<LoadedProject> demo = loadProject(kDemo);
  ASSERT_TRUE(demo);
  ConvertOptions embed;
  embed.embedTextures = true;
  embed.keepCurveNames = true;   // the string table as loaded, byte for byte
  ASSERT_TRUE(writeCompiledProject(*demo->project, dir / "demo.hrt", embed));
  const std::string hrt = testing::readFile(dir / "demo.hrt");
  Result<LoadedProject> fromBytes = loadProject(bytesOf(hrt), "demo.tbg");   // the name misleads: content decides
  ASSERT_TRUE(fromBytes) << fromBytes.error().toString();
  EXPECT_EQ(fromBytes->project->strings, demo->project->strings);
  // By default the timed values' names stay out of the file; every other name is there.
  embed.keepCurveNames = false;
  ASSERT_TRUE(writeCompiledProject(*demo->project, dir / "shared.hrt", embed));
  const std::string shared = testing::readFile(dir / "shared.hrt");
  Result<LoadedProject> small = loadProject(bytesOf(shared), "shared.hrt");
  ASSERT_TRUE(small) << small.error().toString();
  const Project& a = *demo->project;
  const Project& b = *small->project;
  EXPECT_EQ(b.strings.find("ATV-"), std::string_view::npos);
  EXPECT_LT(b.curves.size(), a.curves.size());
  ASSERT_EQ(b.nodes.size(), a.nodes.size());
  for (Index n = 0; n < a.nodes.size(); ++n) EXPECT_EQ(b.str(b.nodes[n].name), a.str(a.nodes[n].name));
  ASSERT_EQ(b.sprites.size(), a.sprites.size());
  for (Index k = 0; k < a.sprites.size(); ++k) EXPECT_EQ(b.str(b.sprites[k].name), a.str(a.sprites[k].name));
  ASSERT_EQ(b.metas.size(), a.metas.size());
  for (Index m = 0; m < a.metas.size(); ++m) EXPECT_EQ(b.str(b.metas[m].value), a.str(a.metas[m].value));
  const std::string zip = demoArchive(dir);
  ScriptedReader reader(zip, zip.size());
  Result<LoadedProject> fromReader = loadProject(reader, "demo.tbg");
  ASSERT_TRUE(fromReader) << fromReader.error().toString();
  EXPECT_EQ(fromReader->project->clips.size(), demo->project->clips.size());
}

TEST(LoadFromMemory, HostileInputsAreErrorsNamingTheInput) {
  TempDir dir;
  const std::string zip = demoArchive(dir);
  for (const auto& [bytes, name] : std::vector<std::pair<std::string, std::string>>{
           {"", "empty"}, {"PK", "two"}, {"<stages/>", "stage.xml"}, {zip.substr(0, zip.size() / 2), "half.tbg"},
           {zip.substr(0, 30), "head.tbg"}}) {
    Result<LoadedProject> r = loadProject(bytesOf(bytes), name);
    ASSERT_FALSE(r) << name;
    EXPECT_EQ(r.error().where.file, name) << r.error().toString();
  }
  LoadOptions small;
  small.limits.maxTotalBytes = zip.size() - 1;
  Result<LoadedProject> limited = loadProject(bytesOf(zip), "big.tbg", small);
  ASSERT_FALSE(limited);
  EXPECT_NE(limited.error().message.find("exceeds the limit"), std::string::npos) << limited.error().toString();
}

TEST(LoadFromMemory, HostileReadersAreErrorsNotCrashes) {
  TempDir dir;
  const std::string zip = demoArchive(dir);
  {
    ScriptedReader reader(zip, zip.size());
    reader.failAt = zip.size() - 10;
    Result<LoadedProject> r = loadProject(reader, "failing.tbg");
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().where.file, "failing.tbg");
    EXPECT_NE(r.error().message.find("disk on fire"), std::string::npos) << r.error().message;
  }
  {
    ScriptedReader reader(zip, zip.size());
    reader.failAt = 0;
    Result<LoadedProject> r = loadProject(reader, "first.tbg");
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("first bytes"), std::string::npos) << r.error().message;
  }
  {
    ScriptedReader reader(zip, zip.size() + 1);
    EXPECT_FALSE(loadProject(reader, "longer.tbg"));
  }
  {
    ScriptedReader reader(zip, zip.size() - 1);
    EXPECT_FALSE(loadProject(reader, "shorter.tbg"));
  }
  {
    ScriptedReader reader(zip, std::numeric_limits<uint64_t>::max());
    Result<LoadedProject> r = loadProject(reader, "huge.tbg");
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("exceeds the limit"), std::string::npos) << r.error().message;
    EXPECT_EQ(reader.reads, 1);   // the first bytes, to tell what it is
  }
}

}  // namespace
}  // namespace hrt
