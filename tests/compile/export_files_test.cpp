// hrt::readExportFile: a file of the export a project came from, whatever the container.
#include <gtest/gtest.h>

#include <filesystem>

#include "hrt/convert.hpp"
#include "hrt/load.hpp"
#include "io/io_test_helpers.hpp"

namespace hrt {
namespace {

namespace fs = std::filesystem;

const std::string kDemo = std::string(HRT_SOURCE_DIR) + "/examples/demo";
const std::string kLooseDemo = std::string(HRT_SOURCE_DIR) + "/examples/demo_loose.tbg";

// The project, or null after a failure that names the load error.
std::shared_ptr<const Project> load(const std::string& path) {
  Result<LoadedProject> r = loadProject(path);
  if (!r) ADD_FAILURE() << r.error().toString();
  return r ? r->project : nullptr;
}

TEST(ExportFiles, TheSoundOfAFolderAnArchiveAndACompiledFileAlike) {
  const std::string wav = testing::readFile(kDemo + "/audio/hop.wav");
  ASSERT_GT(wav.size(), 44u);
  testing::TempDir dir;
  auto folder = load(kDemo);
  ASSERT_TRUE(folder);
  ASSERT_TRUE(writeCompiledProject(*folder, dir / "demo.hrt", {}));
  for (const std::string& path : {kDemo, kLooseDemo, std::string(dir / "demo.hrt")}) {
    SCOPED_TRACE(path);
    auto p = load(path);
    ASSERT_TRUE(p);
    ASSERT_EQ(p->sounds.size(), 1u);
    Result<std::string> bytes = readExportFile(*p, p->str(p->sounds[0].path));
    ASSERT_TRUE(bytes) << bytes.error().toString();
    EXPECT_EQ(*bytes, wav);
  }
}

TEST(ExportFiles, MissingAndEscapingPathsAreErrors) {
  auto p = load(kLooseDemo);
  ASSERT_TRUE(p);
  Result<std::string> missing = readExportFile(*p, "audio/none.wav");
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().where.file, "audio/none.wav");
  EXPECT_NE(missing.error().message.find("not found"), std::string::npos) << missing.error().toString();
  for (const char* path : {"../demo/stage.xml", "/etc/passwd", "audio/../../x", "", "a\\..\\..\\b"}) {
    SCOPED_TRACE(path);
    EXPECT_FALSE(readExportFile(*p, path));
  }
  LoadLimits small;
  small.maxFileBytes = 16;
  EXPECT_FALSE(readExportFile(*p, "audio/hop.wav", small));
}

TEST(ExportFiles, AnEmbeddedFileWithoutItsExportSaysSo) {
  testing::TempDir dir;
  fs::copy(kDemo, dir / "demo", fs::copy_options::recursive);
  auto p = load(dir / "demo");
  ASSERT_TRUE(p);
  ConvertOptions options;
  options.embedTextures = true;
  ASSERT_TRUE(writeCompiledProject(*p, dir / "demo.hrt", options));
  fs::remove_all(dir / "demo");
  auto embedded = load(dir / "demo.hrt");
  ASSERT_TRUE(embedded);
  Result<std::string> bytes = readExportFile(*embedded, "audio/hop.wav");
  ASSERT_FALSE(bytes);
  EXPECT_FALSE(bytes.error().toString().empty());
}

}  // namespace
}  // namespace hrt
