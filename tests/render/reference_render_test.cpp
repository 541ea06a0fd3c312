// Renders selected conformance frames twice with the same rasteriser — from hrt's own pose and
// from the reference's draw list and meshes (../shared/conformance) — and requires the images to
// match. The renders are never written to the repository (the samples carry no licence).
//
// Loose-sprite exports have no reference draws (the SDK cannot draw them); their expected draws come
// from ../shared/conformance-loose, which models neither masks nor meshes. For them both sides are
// drawn as rigid, unmasked quads: hrt's draw list (its matrices, sprites and order) against the
// expected one, each sprite found by name in the sheet.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include "hrt/textures.hpp"
#include "hrt/load.hpp"
#include "hrt/render.hpp"

namespace hrt {
namespace {

namespace fs = std::filesystem;
const fs::path kShared = fs::path(HRT_SOURCE_DIR) / ".." / "shared";

constexpr int32_t kSize = 256;
constexpr int kMaxChannelDifference = 4;   // out of 255

Affine affineOf(const nlohmann::json& m) {
  return Affine{m[0].get<double>(), m[1].get<double>(), m[2].get<double>(),
                m[3].get<double>(), m[4].get<double>(), m[5].get<double>()};
}

Index spriteNamed(const Project& p, Index sheet, const std::string& name) {
  const Sheet& s = p.sheets[sheet];
  for (Index k = 0; k < s.spriteOfKey.count; ++k) {
    const Index sp = p.spriteSlots[s.spriteOfKey.first + k];
    if (sp != kNoIndex && p.str(p.sprites[sp].name) == name) return sp;
  }
  return kNoIndex;
}

// Draw data from the reference's draw list for one frame.
bool referenceDrawData(const Project& p, const ClipPose& pose, const nlohmann::json& draws, DrawData& out) {
  out.clear();
  const Clip& clip = p.clips[pose.clip()];
  for (const auto& d : draws) {
    Index play = kNoIndex;
    for (Index k = 0; k < clip.plays.count; ++k) {
      if (p.str(p.plays[clip.plays.first + k].name) == d["play"].get<std::string>()) play = k;
    }
    if (play == kNoIndex) return false;
    const Index sheet = pose.sheetOfPlay(play);
    const Index sprite = spriteNamed(p, sheet, d["sprite"].get<std::string>());
    if (sprite == kNoIndex) return false;
    MaskSpec mask;
    if (!d["mask"].is_null()) {
      mask.mode = d["mask"]["mode"] == "cutter" ? MaskMode::Cutter : MaskMode::InverseCutter;
      mask.matteSprite = spriteNamed(p, sheet, d["mask"]["matteSprite"].get<std::string>());
      mask.matteMatrix = affineOf(d["mask"]["matteMatrix"]);
    }
    const Affine matrix = affineOf(d["matrix"]);
    const float opacity = d["opacity"].get<float>();
    if (d["mesh"].is_null()) {
      appendSpriteQuad(p, sheet, sprite, matrix, opacity, Color{}, mask, out);
      continue;
    }
    const MeshGrid grid{d["mesh"]["cols"].get<int32_t>(), d["mesh"]["rows"].get<int32_t>()};
    std::vector<Vec2> skinned, unskinned(static_cast<size_t>(grid.cols * grid.rows));
    const auto& xy = d["mesh"]["xy"];
    for (size_t i = 0; i + 1 < xy.size(); i += 2) skinned.push_back({xy[i].get<double>(), xy[i + 1].get<double>()});
    DrawItem item{};
    item.matrix = matrix;
    gridVertices(item, p.sprites[sprite], grid, unskinned);
    appendSpriteMesh(p, sheet, sprite, grid, skinned, unskinned, opacity, Color{}, mask, out);
  }
  return true;
}

// hrt's draw list as rigid, unmasked quads (what conformance-loose describes).
void rigidDrawData(const Project& p, const ClipPose& pose, DrawData& out) {
  out.clear();
  for (const DrawItem& d : pose.draws()) {
    appendSpriteQuad(p, pose.sheetOfPlay(d.play), d.sprite, d.matrix, d.opacity, Color{}, MaskSpec{}, out);
  }
}

// conformance-loose's draws by frame for a reference file whose draws are null (empty otherwise),
// and the resolution that file names.
std::map<double, nlohmann::json> looseDraws(const fs::path& referenceFile, const nlohmann::json& ref,
                                            nlohmann::json& resolution) {
  std::map<double, nlohmann::json> out;
  if (ref["frames"].empty() || !ref["frames"][0]["draws"].is_null()) return out;
  const fs::path file = kShared / "conformance-loose" / referenceFile.parent_path().filename() /
                        referenceFile.filename();
  std::ifstream in(file);
  if (!in) return out;
  const nlohmann::json loose = nlohmann::json::parse(in);
  resolution = loose["resolution"];
  for (const auto& f : loose["frames"]) out[f["frame"].get<double>()] = f["draws"];
  return out;
}

struct Comparison {
  int maxDifference = 0;
  std::string where;
};

TEST(RenderReference, HrtPosesRenderLikeTheReferenceDrawLists) {
  if (!fs::exists(kShared / "conformance") || !fs::exists(kShared / "samples")) {
    GTEST_SKIP() << "../shared/conformance or ../shared/samples not found: reference renders skipped";
  }
  Comparison worst;
  int rendered = 0, renderedLoose = 0;
  for (const auto& exportDir : fs::directory_iterator(kShared / "conformance")) {
    if (!exportDir.is_directory()) continue;
    const std::string name = exportDir.path().filename().string();
    Result<LoadedProject> loaded = loadProject((kShared / "samples" / name).string());
    ASSERT_TRUE(loaded) << loaded.error().toString();
    const Project& p = *loaded->project;
    std::map<Index, RasterImage> textures;
    SoftwareRasterizer rasterizer;
    for (const auto& file : fs::directory_iterator(exportDir.path())) {
      if (file.path().filename() == "curves.json") continue;
      std::ifstream in(file.path());
      const nlohmann::json ref = nlohmann::json::parse(in);
      const Index clip = p.findClip(ref["clip"].get<std::string>());
      ASSERT_NE(clip, kNoIndex) << file.path();
      nlohmann::json resolution = ref["resolution"];
      const std::map<double, nlohmann::json> loose = looseDraws(file.path(), ref, resolution);
      if (resolution.is_null() || p.clips[clip].kind == ClipKind::Props) continue;
      const bool isLoose = !ref["frames"].empty() && ref["frames"][0]["draws"].is_null();
      ASSERT_TRUE(!isLoose || !loose.empty() || !fs::exists(kShared / "conformance-loose"))
          << file.path() << ": no draws, and none in conformance-loose";
      ClipPose pose(p, clip);
      pose.setResolution(resolution.get<std::string>());
      for (Index k = 0; k < p.clips[clip].plays.count; ++k) {
        const Index sheet = pose.sheetOfPlay(k);
        if (sheet == kNoIndex || textures.count(sheet)) continue;
        Result<SheetPixels> px = loadSheetPixels(p, sheet);
        ASSERT_TRUE(px) << px.error().toString();
        textures[sheet] = RasterImage{px->width, px->height, std::move(px->rgba)};
        rasterizer.setTexture(sheet, &textures[sheet]);
      }
      DrawSettings settings;
      settings.step = 4;   // the reference meshes' discretization step
      DrawDataBuilder builder(pose, settings);
      const double length = ref["length"].get<double>();
      for (double want : {1.0, std::floor(length / 2), std::floor(length)}) {
        for (const auto& frame : ref["frames"]) {
          if (frame["frame"].get<double>() != want) continue;
          const auto looseFrame = loose.find(want);
          const nlohmann::json& draws = isLoose ? (looseFrame == loose.end() ? nlohmann::json() : looseFrame->second)
                                                : frame["draws"];
          if (!draws.is_array() || draws.empty()) continue;
          DrawData mine, theirs;
          pose.evaluate(want);
          if (isLoose) {
            rigidDrawData(p, pose, mine);
            ++renderedLoose;
          } else {
            builder.build(pose, mine);
          }
          ASSERT_TRUE(referenceDrawData(p, pose, draws, theirs)) << file.path() << " frame " << want;
          Bounds view = boundsOf(theirs);
          const double margin = 0.05 * std::max(view.x1 - view.x0, view.y1 - view.y0);
          const Affine toPixel = viewTransform(view.x0 - margin, view.y0 - margin, view.x1 + margin,
                                               view.y1 + margin, kSize, kSize);
          RasterImage a{kSize, kSize, std::vector<uint8_t>(kSize * kSize * 4, 0)};
          RasterImage b = a;
          rasterizer.draw(mine, toPixel, a);
          rasterizer.draw(theirs, toPixel, b);
          int diff = 0;
          for (size_t i = 0; i < a.rgba.size(); ++i) diff = std::max(diff, std::abs(a.rgba[i] - b.rgba[i]));
          ++rendered;
          if (diff > worst.maxDifference) {
            worst = {diff, name + "/" + ref["clip"].get<std::string>() + " frame " + std::to_string(want)};
          }
          EXPECT_LE(diff, kMaxChannelDifference) << name << " " << ref["clip"] << " frame " << want;
          break;
        }
      }
    }
  }
  std::printf("[render] %d frames (%d of loose-sprite exports) rendered from hrt and from the reference: largest "
              "channel difference %d/255%s%s\n",
              rendered, renderedLoose, worst.maxDifference, worst.where.empty() ? "" : " at ", worst.where.c_str());
  EXPECT_GT(rendered, 0);
}

}  // namespace
}  // namespace hrt
