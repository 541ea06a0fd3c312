// render::sheetImage: the runtime's sheet pixels (embedded PNGs, PNG files of a folder) equal the
// importer's, and what it cannot read (sheets inside an archive) is an error naming the importer.
#include <gtest/gtest.h>

#include "hrt/convert.hpp"
#include "hrt/load.hpp"
#include "hrt/textures.hpp"
#include "io/io_test_helpers.hpp"
#include "render/sheet_image.hpp"

namespace hrt {
namespace {

using testing::TempDir;

const std::string kDemo = std::string(HRT_SOURCE_DIR) + "/examples/demo";

std::shared_ptr<const Project> compiled(const std::string& exportPath, const std::string& out, bool embed) {
  Result<LoadedProject> loaded = loadProject(exportPath);
  EXPECT_TRUE(loaded) << loaded.error().toString();
  ConvertOptions options;
  options.embedTextures = embed;
  EXPECT_TRUE(writeCompiledProject(*loaded->project, out, options));
  Result<LoadedProject> opened = openCompiledProject(out);
  EXPECT_TRUE(opened) << opened.error().toString();
  return opened ? opened->project : nullptr;
}

TEST(SheetImage, EmbeddedAndFolderSheetsDecodeAsTheImporterDoes) {
  TempDir dir;
  for (bool embed : {true, false}) {
    auto project = compiled(kDemo, dir / (embed ? "embedded.hrt" : "referenced.hrt"), embed);
    ASSERT_TRUE(project);
    ASSERT_FALSE(project->sheets.empty());
    for (Index s = 0; s < project->sheets.size(); ++s) {
      Result<image::Image> runtime = render::sheetImage(*project, s, {});
      Result<SheetPixels> importer = loadSheetPixels(*project, s);
      ASSERT_TRUE(runtime && importer) << (runtime ? importer.error().toString() : runtime.error().toString());
      EXPECT_EQ(runtime->width, importer->width);
      EXPECT_EQ(runtime->height, importer->height);
      EXPECT_EQ(runtime->rgba, importer->rgba) << (embed ? "embedded" : "referenced") << " sheet " << s;
    }
  }
}

TEST(SheetImage, SheetsInsideAnArchiveNeedTheImporter) {
  TempDir dir;
  const std::string tbg = dir / "demo.tbg";
  testing::zipFolder(kDemo, tbg, "", true);
  auto project = compiled(tbg, dir / "from_archive.hrt", false);
  ASSERT_TRUE(project);
  Result<image::Image> runtime = render::sheetImage(*project, 0, {});
  ASSERT_FALSE(runtime);
  EXPECT_NE(runtime.error().message.find("importer"), std::string::npos) << runtime.error().toString();
  EXPECT_NE(runtime.error().message.find("--embed-textures"), std::string::npos);
  EXPECT_TRUE(loadSheetPixels(*project, 0));   // the importer reads the archive
}

TEST(SheetImage, ALimitSmallerThanTheFileIsAnError) {
  TempDir dir;
  auto project = compiled(kDemo, dir / "referenced.hrt", false);
  ASSERT_TRUE(project);
  LoadLimits tiny;
  tiny.maxFileBytes = 16;
  Result<image::Image> runtime = render::sheetImage(*project, 0, tiny);
  ASSERT_FALSE(runtime);
  EXPECT_NE(runtime.error().message.find("exceeds the limit"), std::string::npos) << runtime.error().toString();
}

}  // namespace
}  // namespace hrt
