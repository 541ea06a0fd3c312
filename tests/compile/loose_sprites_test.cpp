#include "compile/loose_sprites.hpp"

#include <gtest/gtest.h>

#include "io/directory_source.hpp"
#include "io/io_test_helpers.hpp"
#include "image/png.hpp"

namespace hrt::compile {
namespace {

namespace fs = std::filesystem;
using hrt::testing::encodeTestPng;
using hrt::testing::samplesDir;
using hrt::testing::solidPng;
using hrt::testing::TempDir;
using hrt::testing::writeFile;

std::unique_ptr<io::ExportSource> open(const std::string& path) {
  auto source = io::openExport(path, {});
  if (!source) ADD_FAILURE() << source.error().toString();
  return source ? std::move(source).value() : nullptr;
}

std::string crop(int x, int y, int w, int h) {
  return "<crop centreX=\"1.5\" centreY=\"-2\" pivotX=\"1.5\" pivotY=\"-2\" scaleX=\"0.5\" "
         "scaleY=\"0.25\" rectX=\"" +
         std::to_string(x) + "\" rectY=\"" + std::to_string(y) + "\" rectWidth=\"" +
         std::to_string(w) + "\" rectHeight=\"" + std::to_string(h) + "\"/>";
}

// Packed rects lie inside the sheet, and with their own 1-pixel border they do not overlap.
void expectValidPacking(const xml::SpriteSheetDoc& sheet) {
  ASSERT_TRUE(sheet.width && sheet.height);
  const int32_t W = *sheet.width, H = *sheet.height;
  EXPECT_TRUE(sheet.packed);
  EXPECT_TRUE(sheet.filename.empty());
  EXPECT_EQ(W & (W - 1), 0) << "width " << W << " is a power of two";
  for (size_t i = 0; i < sheet.sprites.size(); ++i) {
    const xml::SpriteDoc& a = sheet.sprites[i];
    EXPECT_TRUE(a.rectValid);
    EXPECT_GT(a.w, 0);
    EXPECT_GT(a.h, 0);
    EXPECT_GE(a.x, 1) << a.name;
    EXPECT_GE(a.y, 1) << a.name;
    EXPECT_LE(a.x + a.w + 1, W) << a.name;
    EXPECT_LE(a.y + a.h + 1, H) << a.name;
    for (size_t j = i + 1; j < sheet.sprites.size(); ++j) {
      const xml::SpriteDoc& b = sheet.sprites[j];
      const bool apart = a.x + a.w + 2 <= b.x || b.x + b.w + 2 <= a.x || a.y + a.h + 2 <= b.y ||
                         b.y + b.h + 2 <= a.y;
      EXPECT_TRUE(apart) << a.name << " and " << b.name << " are closer than 2 pixels";
    }
  }
}

void expectSameSheets(const xml::SpriteSheetFile& a, const xml::SpriteSheetFile& b) {
  ASSERT_EQ(a.sheets.size(), b.sheets.size());
  for (size_t i = 0; i < a.sheets.size(); ++i) {
    const xml::SpriteSheetDoc& x = a.sheets[i];
    const xml::SpriteSheetDoc& y = b.sheets[i];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.resolution, y.resolution);
    EXPECT_EQ(x.width, y.width);
    EXPECT_EQ(x.height, y.height);
    ASSERT_EQ(x.sprites.size(), y.sprites.size());
    for (size_t k = 0; k < x.sprites.size(); ++k) {
      const xml::SpriteDoc& s = x.sprites[k];
      const xml::SpriteDoc& t = y.sprites[k];
      EXPECT_EQ(s.name, t.name);
      EXPECT_EQ(std::tie(s.x, s.y, s.w, s.h, s.sourceX, s.sourceY),
                std::tie(t.x, t.y, t.w, t.h, t.sourceX, t.sourceY))
          << s.name;
      EXPECT_EQ(s.sourceImage, t.sourceImage);
      EXPECT_EQ(s.file, t.file);
      EXPECT_EQ(std::tie(s.offsetX, s.offsetY, s.scaleX, s.scaleY, s.angleDegrees),
                std::tie(t.offsetX, t.offsetY, t.scaleX, t.scaleY, t.angleDegrees));
    }
  }
}

size_t countWarnings(const Diagnostics& d, const std::string& text) {
  return static_cast<size_t>(std::count_if(d.begin(), d.end(), [&](const Diagnostic& x) {
    return x.severity == Severity::Warning && x.message.find(text) != std::string::npos;
  }));
}

// A small loose export: two resolutions (written in reverse order), cropped and whole sprites,
// an image without crop and a crop without image.
void writeLooseExport(const fs::path& root) {
  writeFile(root / "stage.xml", "<stages/>");
  const fs::path hd = root / "sprites/sheet_A/HD";
  std::vector<uint8_t> gradient(10 * 8 * 4);
  for (size_t i = 0; i < gradient.size(); i += 4) {
    gradient[i] = static_cast<uint8_t>(i);
    gradient[i + 1] = static_cast<uint8_t>(255 - i / 2);
    gradient[i + 2] = 7;
    gradient[i + 3] = static_cast<uint8_t>(i % 3 == 0 ? 255 : 100);
  }
  writeFile(hd / "b.png", encodeTestPng(10, 8, gradient));
  writeFile(hd / "b.png.sprite", crop(2, 1, 6, 5));
  writeFile(hd / "a.png", solidPng(4, 3, 255, 0, 0, 255));
  writeFile(hd / "a.png.sprite",  // no rect: the whole PNG
            "<crop centreX=\"0\" centreY=\"0\" scaleX=\"1\" scaleY=\"1\"/>");
  writeFile(hd / "bake_c.png", solidPng(2, 2, 0, 0, 255, 255));
  writeFile(hd / "ghost.png.sprite", crop(0, 0, 1, 1));
  writeFile(hd / "notes.txt", "ignored");
  writeFile(root / "sprites/sheet_A/Alow/a.png", solidPng(2, 2, 0, 255, 0, 128));
  writeFile(root / "sprites/sheet_A/Alow/a.png.sprite", crop(0, 0, 2, 2));
}

TEST(LooseSprites, PacksEachResolutionFolder) {
  TempDir dir;
  writeLooseExport(dir.path());
  auto source = open(dir.str());
  ASSERT_TRUE(source);
  Diagnostics diagnostics;
  auto sheets = readLooseSprites(*source, {}, diagnostics);
  ASSERT_TRUE(sheets) << sheets.error().toString();
  ASSERT_EQ(sheets->sheets.size(), 2u);
  // Resolutions in name order: "Alow" first, so it is the fallback.
  EXPECT_EQ(sheets->sheets[0].resolution, "Alow");
  EXPECT_EQ(sheets->sheets[1].resolution, "HD");
  const xml::SpriteSheetDoc& hd = sheets->sheets[1];
  EXPECT_EQ(hd.name, "sheet_A");
  ASSERT_EQ(hd.sprites.size(), 2u);
  const xml::SpriteDoc& a = hd.sprites[0];
  const xml::SpriteDoc& b = hd.sprites[1];
  EXPECT_EQ(a.name, "a.png");
  EXPECT_EQ(std::tie(a.w, a.h, a.sourceX, a.sourceY), std::make_tuple(4, 3, 0, 0));
  EXPECT_EQ(a.sourceImage, "sprites/sheet_A/HD/a.png");
  EXPECT_EQ(a.file, "sprites/sheet_A/HD/a.png.sprite");
  EXPECT_EQ(b.name, "b.png");
  EXPECT_EQ(std::tie(b.w, b.h, b.sourceX, b.sourceY), std::make_tuple(6, 5, 2, 1));
  // −pivot plus the rect centre's shift from the 10x8 PNG's centre, y up (reference §8.1):
  // x: −1.5 + (2 + 6/2 − 10/2) = −1.5; y: 2 + (8/2 − 1 − 5/2) = 2.5.
  EXPECT_DOUBLE_EQ(b.offsetX, -1.5);
  EXPECT_DOUBLE_EQ(b.offsetY, 2.5);
  EXPECT_DOUBLE_EQ(b.scaleX, 0.5);
  EXPECT_DOUBLE_EQ(b.scaleY, 0.25);
  // 8x7 and 6x5 padded rects: 16 is the first power of two whose packing is not taller.
  EXPECT_EQ(hd.width, 16);
  expectValidPacking(hd);
  expectValidPacking(sheets->sheets[0]);
  EXPECT_EQ(countWarnings(diagnostics, "image without a .png.sprite"), 1u);
  EXPECT_EQ(countWarnings(diagnostics, "crop file without its image ghost.png"), 1u);
}

TEST(LooseSprites, AssemblesTheSheetImage) {
  TempDir dir;
  writeLooseExport(dir.path());
  auto source = open(dir.str());
  ASSERT_TRUE(source);
  Diagnostics diagnostics;
  auto sheets = readLooseSprites(*source, {}, diagnostics);
  ASSERT_TRUE(sheets) << sheets.error().toString();
  const xml::SpriteSheetDoc& hd = sheets->sheets[1];
  auto image = assemblePackedSheet(*source, hd, {});
  ASSERT_TRUE(image) << image.error().toString();
  ASSERT_EQ(image->width, *hd.width);
  ASSERT_EQ(image->height, *hd.height);
  std::vector<bool> covered(static_cast<size_t>(image->width * image->height), false);
  for (const xml::SpriteDoc& s : hd.sprites) {
    auto png = image::decodePng(*source->read(s.sourceImage), s.sourceImage, {});
    ASSERT_TRUE(png);
    for (int y = 0; y < s.h; ++y) {
      for (int x = 0; x < s.w; ++x) {
        const size_t to = (static_cast<size_t>(s.y + y) * image->width + s.x + x) * 4;
        const size_t from = (static_cast<size_t>(s.sourceY + y) * png->width + s.sourceX + x) * 4;
        covered[to / 4] = true;
        for (int c = 0; c < 4; ++c) {
          ASSERT_EQ(image->rgba[to + c], png->rgba[from + c]) << s.name << " " << x << "," << y;
        }
      }
    }
  }
  for (size_t p = 0; p < covered.size(); ++p) {
    if (!covered[p]) {
      ASSERT_EQ(image->rgba[p * 4 + 3], 0) << "pixel " << p << " is transparent";
    }
  }
}

TEST(LooseSprites, CropOutsideItsImageIsAnError) {
  TempDir dir;
  writeFile(dir.path() / "sprites/s/r/a.png", solidPng(4, 4, 0, 0, 0, 255));
  writeFile(dir.path() / "sprites/s/r/a.png.sprite", crop(1, 1, 4, 2));
  auto source = open(dir.str());
  ASSERT_TRUE(source);
  Diagnostics diagnostics;
  auto r = readLooseSprites(*source, {}, diagnostics);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().where.file, "sprites/s/r/a.png.sprite");
  EXPECT_NE(r.error().message.find("crop rect 1,1,4,2 lies outside a.png (4x4)"), std::string::npos)
      << r.error().message;
}

TEST(LooseSprites, BrokenImageIsAnErrorNamingIt) {
  TempDir dir;
  writeFile(dir.path() / "sprites/s/r/a.png", "not a png");
  writeFile(dir.path() / "sprites/s/r/a.png.sprite", crop(0, 0, 1, 1));
  auto source = open(dir.str());
  ASSERT_TRUE(source);
  Diagnostics diagnostics;
  auto r = readLooseSprites(*source, {}, diagnostics);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().where.file, "sprites/s/r/a.png");
}

TEST(LooseSprites, SheetLimits) {
  TempDir dir;
  for (int i = 0; i < 5; ++i) {
    const std::string name = "sprites/s/r/" + std::to_string(i) + ".png";
    writeFile(dir.path() / name, solidPng(30, 30, 0, 0, 0, 255));
    writeFile(dir.path() / (name + ".sprite"), crop(0, 0, 30, 30));
  }
  auto source = open(dir.str());
  ASSERT_TRUE(source);
  Diagnostics diagnostics;
  LoadLimits limits;
  limits.maxImageSide = 64;  // 32x32 padded cells: four fit, five do not
  auto r = readLooseSprites(*source, limits, diagnostics);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().toString(), "sprites/s/r: 5 sprites do not fit in one 64x64 sheet");
  limits.maxImageSide = 31;  // one sprite plus its border is 32
  auto tooBig = readLooseSprites(*source, limits, diagnostics);
  ASSERT_FALSE(tooBig);
  EXPECT_EQ(tooBig.error().where.file, "sprites/s/r/0.png.sprite");
  limits.maxImageSide = 100;  // not a power of two: the last width tried is the limit itself
  auto fits = readLooseSprites(*source, limits, diagnostics);
  ASSERT_TRUE(fits) << fits.error().toString();
  EXPECT_EQ(fits->sheets[0].width, 100);
}

TEST(LooseSprites, NoSpritesFolderGivesNoSheets) {
  TempDir dir;
  writeFile(dir.path() / "stage.xml", "<stages/>");
  auto source = open(dir.str());
  ASSERT_TRUE(source);
  Diagnostics diagnostics;
  auto r = readLooseSprites(*source, {}, diagnostics);
  ASSERT_TRUE(r);
  EXPECT_TRUE(r->sheets.empty());
  EXPECT_TRUE(diagnostics.empty());
}

// ---- the real samples ------------------------------------------------------------------------

struct SampleCase {
  const char* folder;
  size_t sheets;
  size_t spritesPerSheet;
  size_t warningsPerSheet;
};

class LooseSpritesSample : public ::testing::TestWithParam<SampleCase> {};

TEST_P(LooseSpritesSample, PacksAndMatchesTheArchivedExport) {
  const SampleCase& c = GetParam();
  const fs::path folder = fs::path(samplesDir()) / c.folder;
  if (!fs::is_directory(folder)) {
    GTEST_SKIP() << "sample export " << folder << " not found (../shared/samples is absent)";
  }
  auto fromFolder = open(folder.string());
  ASSERT_TRUE(fromFolder);
  Diagnostics diagnostics;
  auto sheets = readLooseSprites(*fromFolder, {}, diagnostics);
  ASSERT_TRUE(sheets) << sheets.error().toString();
  ASSERT_EQ(sheets->sheets.size(), c.sheets);
  for (const xml::SpriteSheetDoc& sheet : sheets->sheets) {
    EXPECT_EQ(sheet.sprites.size(), c.spritesPerSheet) << sheet.resolution;
    expectValidPacking(sheet);
  }
  EXPECT_EQ(diagnostics.size(), c.warningsPerSheet * c.sheets);
  for (const Diagnostic& d : diagnostics) EXPECT_EQ(d.severity, Severity::Warning);

  // The same export as a .tbg: at the archive root (stored, as Harmony writes it) and inside a
  // top-level folder (deflated). Both give exactly the folder's result.
  TempDir tmp;
  for (const bool nested : {false, true}) {
    const std::string archive = tmp / (nested ? "nested.tbg" : "root.tbg");
    hrt::testing::zipFolder(folder, archive, nested ? "Export/" : "", /*deflate=*/nested);
    auto fromZip = open(archive);
    ASSERT_TRUE(fromZip);
    Diagnostics zipDiagnostics;
    auto zipSheets = readLooseSprites(*fromZip, {}, zipDiagnostics);
    ASSERT_TRUE(zipSheets) << zipSheets.error().toString();
    expectSameSheets(*sheets, *zipSheets);
    EXPECT_EQ(zipDiagnostics.size(), diagnostics.size());
  }

  // The assembled first sheet carries each sprite's pixels at its packed place.
  const xml::SpriteSheetDoc& first = sheets->sheets[0];
  auto image = assemblePackedSheet(*fromFolder, first, {});
  ASSERT_TRUE(image) << image.error().toString();
  for (const xml::SpriteDoc& s : first.sprites) {
    auto png = image::decodePng(*fromFolder->read(s.sourceImage), s.sourceImage, {});
    ASSERT_TRUE(png);
    const int cx = s.w / 2, cy = s.h / 2;  // spot-check the centre pixel
    const size_t to = (static_cast<size_t>(s.y + cy) * image->width + s.x + cx) * 4;
    const size_t from = (static_cast<size_t>(s.sourceY + cy) * png->width + s.sourceX + cx) * 4;
    EXPECT_TRUE(std::equal(&png->rgba[from], &png->rgba[from] + 4, &image->rgba[to])) << s.name;
  }
}

INSTANTIATE_TEST_SUITE_P(
    LooseSprites, LooseSpritesSample,
    ::testing::Values(SampleCase{"tbg_carcity_manhole", 1, 6, 0},
                      SampleCase{"tbg_carcity_bulldozer", 1, 22, 0},
                      // 18 baked images per palette have no crop file.
                      SampleCase{"tbg_sly_character", 2, 142, 18},
                      // 38-Anchor_Prop-1.png.sprite has no image (an empty anchor drawing).
                      SampleCase{"perry_gamesdk_sprites_props", 2, 103, 1}),
    [](const ::testing::TestParamInfo<SampleCase>& param) {
      std::string name = param.param.folder;
      for (char& ch : name) {
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      }
      return name;
    });

}  // namespace
}  // namespace hrt::compile
