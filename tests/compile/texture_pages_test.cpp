// Sheets larger than the engine's largest texture side, repacked into pages
// (LoadOptions::maxTextureSide, src/compile/texture_pages.hpp).
#include <gtest/gtest.h>

#include <filesystem>

#include "hrt/convert.hpp"
#include "hrt/textures.hpp"
#include "hrt/load.hpp"
#include "hrt/render.hpp"
#include "io/io_test_helpers.hpp"
#include "image/png.hpp"

namespace hrt {
namespace {

namespace fs = std::filesystem;

const std::string kDemo = std::string(HRT_SOURCE_DIR) + "/examples/demo";

std::shared_ptr<const Project> load(const std::string& path, uint32_t maxSide) {
  LoadOptions options;
  options.maxTextureSide = maxSide;
  Result<LoadedProject> r = loadProject(path, options);
  if (!r) ADD_FAILURE() << r.error().toString();
  return r ? r->project : nullptr;
}

// Every sprite of `sheet`, cut out of the texture that holds it.
std::vector<std::vector<uint8_t>> spritePixels(const Project& p, Index sheet) {
  std::vector<std::vector<uint8_t>> out;
  std::map<Index, SheetPixels> textures;
  const Range slots = p.sheets[sheet].spriteOfKey;
  for (Index k = slots.first; k < slots.end(); ++k) {
    const Index s = p.spriteSlots[k];
    if (s == kNoIndex) continue;
    const Index t = p.textureOf(sheet, s);
    if (!textures.count(t)) {
      Result<SheetPixels> px = loadSheetPixels(p, t);
      EXPECT_TRUE(px) << px.error().toString();
      if (!px) return out;
      textures[t] = std::move(*px);
    }
    const SheetPixels& img = textures[t];
    const Sprite& sp = p.sprites[s];
    std::vector<uint8_t> cut;
    for (int32_t y = 0; y < sp.h; ++y) {
      const size_t row = (static_cast<size_t>(sp.y + y) * img.width + sp.x) * 4;
      cut.insert(cut.end(), img.rgba.begin() + row, img.rgba.begin() + row + sp.w * 4);
    }
    out.push_back(std::move(cut));
  }
  return out;
}

// A render of `clip` at `frame`, each texture the draw data names loaded.
std::vector<uint8_t> render(const Project& p, const std::string& clip, double frame) {
  ClipPose pose(p, p.findClip(clip));
  DrawDataBuilder builder(pose, DrawSettings{});
  DrawData data;
  pose.evaluate(frame);
  builder.build(pose, data);
  std::map<Index, RasterImage> textures;
  SoftwareRasterizer rasterizer;
  for (const RenderBatch& b : data.batches) {
    for (const Index t : {b.sheet, b.matteSheet}) {
      if (t == kNoIndex || textures.count(t)) continue;
      Result<SheetPixels> px = loadSheetPixels(p, t);
      EXPECT_TRUE(px) << px.error().toString();
      if (!px) return {};
      textures[t] = RasterImage{px->width, px->height, std::move(px->rgba)};
      rasterizer.setTexture(t, &textures[t]);
    }
  }
  RasterImage image{200, 250, std::vector<uint8_t>(200 * 250 * 4, 0)};
  rasterizer.draw(data, viewTransform(-200, -230, 200, 270, 200, 250), image);
  return image.rgba;
}

int largestDifference(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
  EXPECT_EQ(a.size(), b.size());
  int worst = 0;
  for (size_t i = 0; i < a.size() && i < b.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
  return worst;
}

TEST(TexturePages, ASheetOverTheSideBecomesPagesWithTheSamePixels) {
  auto whole = load(kDemo, 0);
  auto paged = load(kDemo, 400);   // the hd sheet is 1024x512, sd 512x256; the balloon is 120x340
  ASSERT_TRUE(whole && paged);
  EXPECT_TRUE(whole->spriteTextures.empty());
  ASSERT_EQ(paged->spriteTextures.size(), paged->sprites.size());
  const Index hd = paged->chooseSheet(0, "hd");
  const std::vector<Index> pages = paged->texturesOf(hd);
  EXPECT_GE(pages.size(), 3u) << "1024x512 of sprites do not fit two 400x400 pages";
  for (const Index t : pages) {
    EXPECT_LE(paged->sheets[t].width, 400);
    EXPECT_LE(paged->sheets[t].height, 400);
    EXPECT_TRUE(paged->sheets[t].packed);
  }
  EXPECT_EQ(spritePixels(*whole, whole->chooseSheet(0, "hd")), spritePixels(*paged, hd));
  EXPECT_EQ(spritePixels(*whole, whole->chooseSheet(0, "sd")), spritePixels(*paged, paged->chooseSheet(0, "sd")));
}

TEST(TexturePages, FramesDrawnFromPagesMatchTheWholeSheet) {
  auto whole = load(kDemo, 0);
  auto paged = load(kDemo, 400);
  ASSERT_TRUE(whole && paged);
  // Plain drawings, bones and both cutters (whose mattes may sit on another page than the drawing).
  for (const auto& [clip, frame] : {std::pair{"Hop_Idle", 1.0}, {"Hop_Walk", 5.0}, {"Hop_Wave", 5.5}}) {
    SCOPED_TRACE(clip);
    EXPECT_LE(largestDifference(render(*whole, clip, frame), render(*paged, clip, frame)), 1);
  }
  // At this side some mattes do land on another page than what they cut: that case is covered.
  ClipPose pose(*paged, paged->findClip("Hop_Idle"));
  DrawDataBuilder builder(pose, DrawSettings{});
  DrawData data;
  pose.evaluate(1);
  builder.build(pose, data);
  int crossPage = 0;
  for (const RenderBatch& b : data.batches) crossPage += b.mask != MaskMode::None && b.matteSheet != b.sheet;
  EXPECT_GT(crossPage, 0);
}

TEST(TexturePages, ACompiledFileKeepsItsPages) {
  testing::TempDir dir;
  auto paged = load(kDemo, 400);
  ASSERT_TRUE(paged);
  ASSERT_TRUE(writeCompiledProject(*paged, dir / "paged.hrt", {}));
  auto reopened = load(dir / "paged.hrt", 400);
  ASSERT_TRUE(reopened);
  EXPECT_EQ(reopened->sheets.size(), paged->sheets.size());
  EXPECT_EQ(render(*reopened, "Hop_Wave", 5.5), render(*paged, "Hop_Wave", 5.5));
  ConvertOptions embed;
  embed.embedTextures = true;
  ASSERT_TRUE(writeCompiledProject(*paged, dir / "embedded.hrt", embed));
  auto embedded = load(dir / "embedded.hrt", 0);
  ASSERT_TRUE(embedded);
  EXPECT_EQ(render(*embedded, "Hop_Wave", 5.5), render(*paged, "Hop_Wave", 5.5));

  LoadOptions smaller;
  smaller.maxTextureSide = 256;
  Result<LoadedProject> refused = loadProject(dir / "paged.hrt", smaller);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message.find("convert the export with that side"), std::string::npos)
      << refused.error().toString();
}

TEST(TexturePages, ASpriteLargerThanAPageIsAnError) {
  LoadOptions options;
  options.maxTextureSide = 300;
  Result<LoadedProject> r = loadProject(kDemo, options);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().where.file, "spriteSheets/demo-hd.png");
  EXPECT_NE(r.error().message.find("sprite '20-Balloon-1.png' is 120x340, too large for texture pages of 300"),
            std::string::npos)
      << r.error().toString();
}

TEST(TexturePages, LooseSpritesArePagedToo) {
  const std::string loose = std::string(HRT_SOURCE_DIR) + "/examples/demo_loose.tbg";
  auto whole = load(loose, 0);
  auto paged = load(loose, 400);
  ASSERT_TRUE(whole && paged);
  EXPECT_GE(paged->texturesOf(paged->chooseSheet(0, "hd")).size(), 2u);
  EXPECT_LE(largestDifference(render(*whole, "Hop_Idle", 1), render(*paged, "Hop_Idle", 1)), 1);
}

}  // namespace
}  // namespace hrt
