// Draw data's static streams (render.hpp): a frame built over the previous one leaves the UVs,
// indices, batches and items as they were where the draws are the same, and the colours where
// their opacities are, and says so by keeping staticVersion and colorVersion. Built frame after frame, in order and jumping about, it must equal a frame built
// into fresh draw data, and an unchanged version must mean unchanged static streams: an engine that
// skips the upload then draws what a fresh build would.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "hrt/load.hpp"
#include "hrt/playback.hpp"
#include "hrt/render.hpp"

namespace hrt {
namespace {

namespace fs = std::filesystem;

template <class T>
bool sameBytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

bool sameBatches(const std::vector<RenderBatch>& a, const std::vector<RenderBatch>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    const RenderBatch &x = a[i], &y = b[i];
    if (x.sheet != y.sheet || x.firstIndex != y.firstIndex || x.indexCount != y.indexCount || x.mask != y.mask ||
        x.matteSheet != y.matteSheet || std::memcmp(x.matteRect, y.matteRect, sizeof x.matteRect) != 0) {
      return false;
    }
  }
  return true;
}

bool sameItems(const std::vector<DrawnItem>& a, const std::vector<DrawnItem>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    if (a[i].poseIndex != b[i].poseIndex || a[i].node != b[i].node || a[i].firstIndex != b[i].firstIndex ||
        a[i].indexCount != b[i].indexCount || a[i].prop != b[i].prop) {
      return false;
    }
  }
  return true;
}

struct StaticCopy {
  std::vector<VertexUv> uvs;
  std::vector<VertexColor> colors;
  std::vector<MatteCoord> matteCoords;
  std::vector<uint32_t> indices;
  std::vector<RenderBatch> batches;
  std::vector<DrawnItem> items;
  uint64_t version = 0, colorVersion = 0;
  // What an engine keeps on the GPU: the matte coordinates outside the masked range are static too.
  void take(const DrawData& d) {
    uvs = d.uvs;
    colors = d.colors;
    matteCoords = d.matteCoords;
    indices = d.indices;
    batches = d.batches;
    items = d.items;
    version = d.staticVersion;
    colorVersion = d.colorVersion;
  }
};

// What an engine would draw from `kept` (its copy of the static streams) plus this frame's
// dynamic part is exactly `d`.
void expectKeptCopyDraws(const StaticCopy& kept, const DrawData& d, const std::string& where) {
  ASSERT_TRUE(sameBytes(kept.uvs, d.uvs)) << where;
  ASSERT_TRUE(sameBytes(kept.indices, d.indices)) << where;
  ASSERT_TRUE(sameBatches(kept.batches, d.batches)) << where;
  ASSERT_TRUE(sameItems(kept.items, d.items)) << where;
  ASSERT_EQ(kept.matteCoords.size(), d.matteCoords.size()) << where;
  for (size_t i = 0; i < d.matteCoords.size(); ++i) {
    if (i >= d.maskedVertices.first && i < d.maskedVertices.end) continue;   // uploaded every frame
    ASSERT_EQ(std::memcmp(&kept.matteCoords[i], &d.matteCoords[i], sizeof(MatteCoord)), 0) << where << " vertex " << i;
  }
}

void expectSameDrawData(const DrawData& a, const DrawData& b, const std::string& where) {
  ASSERT_TRUE(sameBytes(a.positions, b.positions)) << where;
  ASSERT_TRUE(sameBytes(a.matteCoords, b.matteCoords)) << where;
  ASSERT_TRUE(sameBytes(a.uvs, b.uvs)) << where;
  ASSERT_TRUE(sameBytes(a.colors, b.colors)) << where;
  ASSERT_TRUE(sameBytes(a.indices, b.indices)) << where;
  ASSERT_TRUE(sameBatches(a.batches, b.batches)) << where;
  ASSERT_TRUE(sameItems(a.items, b.items)) << where;
  ASSERT_EQ(a.maskedVertices.first, b.maskedVertices.first) << where;
  ASSERT_EQ(a.maskedVertices.end, b.maskedVertices.end) << where;
  ASSERT_EQ(a.skinned.size(), b.skinned.size()) << where;
  ASSERT_TRUE(sameBytes(a.influences, b.influences)) << where;
  ASSERT_TRUE(sameBytes(a.boneMatrices, b.boneMatrices)) << where;
}

struct Counts {
  size_t frames = 0, kept = 0, recolored = 0;   // kept: static streams; recolored: only the colours changed
};

// The colours an engine kept are this frame's when colorVersion is the same; a new static part
// always comes with new colours (their vertices moved).
void expectColors(const StaticCopy& kept, const DrawData& d, const std::string& where, Counts& counts) {
  if (d.colorVersion == kept.colorVersion) {
    ASSERT_TRUE(sameBytes(kept.colors, d.colors)) << where;
  } else if (d.staticVersion == kept.version) {
    ++counts.recolored;
  }
  if (d.staticVersion != kept.version) {
    ASSERT_NE(d.colorVersion, kept.colorVersion) << where;
  }
}

// Every clip of `p`: its frames in order, then 200 random jumps, each built over the last and into
// fresh draw data.
void checkProject(const Project& p, const std::string& name, const DrawSettings& settings, Counts& counts) {
  std::mt19937 rng(7);
  for (Index clip = 0; clip < p.clips.size(); ++clip) {
    ClipPose pose(p, clip);
    DrawDataBuilder builder(pose, settings);
    DrawData over;
    StaticCopy kept;
    std::vector<double> frames;
    for (double f = 0; f <= p.clips[clip].length + 1; f += 0.5) frames.push_back(f);
    std::uniform_real_distribution<double> anyFrame(-2, p.clips[clip].length + 3);
    for (int k = 0; k < 200; ++k) frames.push_back(k % 3 == 0 ? std::floor(anyFrame(rng)) : anyFrame(rng));
    for (double f : frames) {
      pose.evaluate(f);
      builder.build(pose, over);
      DrawData fresh;
      builder.build(pose, fresh);
      const std::string where = name + " " + std::string(p.str(p.clips[clip].name)) + " frame " + std::to_string(f);
      expectSameDrawData(over, fresh, where);
      if (over.staticVersion == kept.version) {
        expectKeptCopyDraws(kept, over, where);
        ++counts.kept;
      }
      expectColors(kept, over, where, counts);
      ASSERT_FALSE(::testing::Test::HasFatalFailure());
      kept.take(over);
      ++counts.frames;
    }
  }
}

fs::path samplesDir() { return fs::path(HRT_SOURCE_DIR) / ".." / "shared" / "samples"; }

std::shared_ptr<const Project> load(const std::string& path) {
  auto loaded = loadProject(path);
  EXPECT_TRUE(loaded) << loaded.error().toString();
  return loaded ? loaded->project : nullptr;
}

TEST(DrawDataStaticStreams, TheDemoBuiltOverItselfEqualsFreshBuilds) {
  auto p = load(std::string(HRT_SOURCE_DIR) + "/examples/demo");
  ASSERT_TRUE(p);
  Counts counts;
  checkProject(*p, "demo", DrawSettings{}, counts);
  DrawSettings gpu;
  gpu.gpuSkinning = true;
  gpu.tint = Color{1, 0.5f, 0.25f, 0.75f};
  checkProject(*p, "demo", gpu, counts);
  // The test means something only if frames do keep their static streams, and some (Hop_Walk's
  // fading shadow) change their colours alone.
  EXPECT_GT(counts.kept, counts.frames / 4) << counts.kept << " of " << counts.frames;
  EXPECT_GT(counts.recolored, 10u);
}

TEST(DrawDataStaticStreams, EverySampleBuiltOverItselfEqualsFreshBuilds) {
  if (!fs::exists(samplesDir())) GTEST_SKIP() << "../shared/samples not found";
  Counts counts;
  for (const auto& entry : fs::directory_iterator(samplesDir())) {
    if (!entry.is_directory()) continue;
    auto p = load(entry.path().string());
    ASSERT_TRUE(p);
    checkProject(*p, entry.path().filename().string(), DrawSettings{}, counts);
    if (HasFatalFailure()) return;
  }
  EXPECT_GT(counts.kept, counts.frames / 4) << counts.kept << " of " << counts.frames;
  std::printf("static streams kept in %zu of %zu frames, and only the colours changed in %zu\n", counts.kept,
              counts.frames, counts.recolored);
}

TEST(DrawDataStaticStreams, VersionsAreNeverShared) {
  auto p = load(std::string(HRT_SOURCE_DIR) + "/examples/demo");
  ASSERT_TRUE(p);
  ClipPose pose(*p, p->findClip("Hop_Walk"));
  DrawDataBuilder builder(pose, {});
  pose.evaluate(1);
  DrawData a, b;
  builder.build(pose, a);
  builder.build(pose, b);
  EXPECT_NE(a.staticVersion, 0u);
  EXPECT_NE(a.staticVersion, b.staticVersion);   // same content, but two objects a renderer must tell apart
  const uint64_t kept = a.staticVersion;
  builder.build(pose, a);
  EXPECT_EQ(a.staticVersion, kept);              // the same frame again keeps it
  EXPECT_NE(a.colorVersion, b.colorVersion);
  DrawData copy = a;
  EXPECT_EQ(copy.staticVersion, kept);           // a copy holds the same streams
  a.clear();
  EXPECT_NE(a.staticVersion, kept);
  builder.build(pose, a);
  EXPECT_NE(a.staticVersion, kept);
  // Appending outside a frame (appendSpriteQuad, append after clear) changes it every time.
  const uint64_t before = a.staticVersion;
  builder.append(pose, 0, 1, a);
  EXPECT_NE(a.staticVersion, before);
}

TEST(DrawDataStaticStreams, AnInstanceWithPropsKeepsItsStaticStreamsOnlyWhenTheyAreTheSame) {
  auto p = load(std::string(HRT_SOURCE_DIR) + "/examples/demo");
  ASSERT_TRUE(p);
  // `every` builds its draw data every frame, `other` every second frame: on those frames both
  // must be the same, whatever each kept.
  ClipInstance every(p), other(p);
  for (ClipInstance* inst : {&every, &other}) {
    ASSERT_TRUE(inst->play("Hop_Walk"));
    ASSERT_TRUE(inst->attachProp("Hop_Props", "Hop_Balloon", "Hop_Hand_R"));
  }
  StaticCopy kept;
  size_t keptFrames = 0;
  Counts counts;
  for (int step = 0; step < 120; ++step) {
    if (step == 40) {
      for (ClipInstance* inst : {&every, &other}) ASSERT_TRUE(inst->play("Hop_Wave"));
    }
    if (step == 80) {
      for (ClipInstance* inst : {&every, &other}) ASSERT_TRUE(inst->play("Hop_Idle"));
    }
    every.update(1.0 / 60);
    other.update(1.0 / 60);
    const DrawData& d = every.drawData();
    const std::string where = "step " + std::to_string(step);
    if (d.staticVersion == kept.version) {
      expectKeptCopyDraws(kept, d, where);
      ++keptFrames;
    }
    expectColors(kept, d, where, counts);
    bool propDrawn = false;
    for (const DrawnItem& item : d.items) propDrawn = propDrawn || item.prop != kNoIndex;
    EXPECT_TRUE(propDrawn) << where;
    kept.take(d);
    if (step % 2 == 0) expectSameDrawData(d, other.drawData(), where);
    if (HasFatalFailure()) return;
  }
  EXPECT_GT(keptFrames, 30u);
  EXPECT_GT(counts.recolored, 10u);
}

}  // namespace
}  // namespace hrt
