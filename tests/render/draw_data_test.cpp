// Draw data (render.hpp): sprite quads and meshes, batching, masks, deformation, GPU skinning
// data and buffer reuse (reference §8, §10, §11, §12).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "hrt/deform.hpp"
#include "hrt/evaluate.hpp"
#include "hrt/load.hpp"
#include "hrt/render.hpp"
#include "report/pose_report.hpp"
#include "support/mini_export.hpp"
#include "support/vertex_view.hpp"

namespace hrt {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string demoExport() { return std::string(HRT_SOURCE_DIR) + "/examples/demo"; }
fs::path samplesDir() { return fs::path(HRT_SOURCE_DIR) / ".." / "shared" / "samples"; }
fs::path conformanceDir() { return fs::path(HRT_SOURCE_DIR) / ".." / "shared" / "conformance"; }

std::shared_ptr<const Project> load(const std::string& path) {
  auto loaded = loadProject(path);
  EXPECT_TRUE(loaded) << loaded.error().toString();
  return loaded ? loaded->project : nullptr;
}

std::shared_ptr<const Project> loadDemo() { return load(demoExport()); }

std::shared_ptr<const Project> loadWishling() {
  if (!fs::exists(samplesDir() / "wishling")) return nullptr;
  return load((samplesDir() / "wishling").string());
}

#define SKIP_WITHOUT_SAMPLES(p) \
  if (!(p)) GTEST_SKIP() << "../shared/samples/wishling not found"

// The sample exports with bone deformation that are present.
std::vector<std::pair<std::string, std::shared_ptr<const Project>>> deformedSamples() {
  std::vector<std::pair<std::string, std::shared_ptr<const Project>>> v;
  for (const char* name : {"wishling", "perry_gamingsdk_xml"}) {
    if (fs::exists(samplesDir() / name)) v.emplace_back(name, load((samplesDir() / name).string()));
  }
  return v;
}

// The sprite called `name` in `sheet`, or kNoIndex.
Index spriteOf(const Project& p, Index sheet, std::string_view name) {
  const Range keys = p.sheets[sheet].spriteOfKey;
  for (uint32_t k = 0; k < keys.count; ++k) {
    const Index s = p.spriteSlots[keys.first + k];
    if (s != kNoIndex && p.str(p.sprites[s].name) == name) return s;
  }
  return kNoIndex;
}

std::string nodeName(const Project& p, const DrawItem& d) { return std::string(p.str(p.nodes[d.node].name)); }

Vec2 applyAffine(const Affine& m, double x, double y) { return {m.a * x + m.c * y + m.tx, m.b * x + m.d * y + m.ty}; }

Affine inverseAffine(const Affine& m) {
  const double det = m.a * m.d - m.b * m.c;
  Affine r{m.d / det, -m.b / det, -m.c / det, m.a / det, 0, 0};
  r.tx = -(r.a * m.tx + r.c * m.ty);
  r.ty = -(r.b * m.tx + r.d * m.ty);
  return r;
}

double signedArea(const test::Vertex& a, const test::Vertex& b, const test::Vertex& c) {
  return (double(b.x) - a.x) * (double(c.y) - a.y) - (double(b.y) - a.y) * (double(c.x) - a.x);
}

// Every triangle of `data` from index `first` on is counter-clockwise (or degenerate).
void expectCounterClockwise(const DrawData& data, size_t first = 0) {
  ASSERT_EQ(data.indices.size() % 3, 0u);
  for (size_t i = first; i < data.indices.size(); i += 3) {
    const double area = signedArea(test::vertexAt(data, data.indices[i]), test::vertexAt(data, data.indices[i + 1]),
                                   test::vertexAt(data, data.indices[i + 2]));
    EXPECT_GE(area, 0) << "triangle " << i / 3;
  }
}

// Vertex ranges of the draws of a pose, as the builder lays them out: a quad (4 vertices) or the
// step's grid per draw, in draw order.
struct DrawSpan {
  size_t firstVertex, vertexCount, indexCount;
  MeshGrid grid;
};
std::vector<DrawSpan> drawSpans(const ClipPose& pose, int32_t step) {
  std::vector<DrawSpan> spans;
  size_t v = 0;
  for (const DrawItem& d : pose.draws()) {
    const Sprite& s = pose.project().sprites[d.sprite];
    const MeshGrid g = d.bones.count > 0 ? meshGrid(s.w, s.h, step) : MeshGrid{2, 2};
    const size_t n = size_t(g.cols) * size_t(g.rows);
    spans.push_back({v, n, 6 * size_t(g.cols - 1) * size_t(g.rows - 1), g});
    v += n;
  }
  return spans;
}

// Calls f(clip, frame) for a clip's frames from 0 to length + 2 in half frames.
template <class F>
void forFrames(const Project& p, Index clip, F&& f) {
  for (double frame = 0; frame <= p.clips[clip].length + 2; frame += 0.5) f(frame);
}

// ---- DrawData -------------------------------------------------------------------------------

TEST(RenderDrawData, ClearEmptiesEveryBufferAndKeepsCapacity) {
  DrawData d;
  d.positions.resize(10);
  d.uvs.resize(10);
  d.colors.resize(10);
  d.matteCoords.resize(10);
  d.indices.resize(30);
  d.batches.resize(3);
  d.skinned.resize(2);
  d.boneMatrices.resize(7);
  d.influences.resize(10);
  d.items.resize(3);
  const auto* vp = d.positions.data();
  const uint64_t version = d.staticVersion;
  d.clear();
  EXPECT_TRUE(d.positions.empty() && d.uvs.empty() && d.colors.empty() && d.matteCoords.empty() && d.indices.empty() &&
              d.batches.empty() && d.skinned.empty() && d.boneMatrices.empty() && d.influences.empty() &&
              d.items.empty() && d.keys.empty());
  EXPECT_NE(d.staticVersion, version);
  EXPECT_GE(d.positions.capacity(), 10u);
  EXPECT_GE(d.indices.capacity(), 30u);
  EXPECT_GE(d.influences.capacity(), 10u);
  d.positions.resize(10);
  EXPECT_EQ(d.positions.data(), vp);
}

// ---- quads ------------------------------------------------------------------------------------

TEST(RenderDrawDataQuad, CornersAreTheMatrixAppliedToTheSpriteRectAndUvsMatchIt) {
  auto p = loadDemo();
  ASSERT_TRUE(p);
  const Index sprite = spriteOf(*p, 0, "3-Hop_Antenna-1.png");
  ASSERT_NE(sprite, kNoIndex);
  const Sprite& s = p->sprites[sprite];
  const Sheet& sheet = p->sheets[0];
  // A rotation by 30°, non-uniform scale and a translation.
  const double c = std::cos(0.5235987755982988), sn = std::sin(0.5235987755982988);
  const Affine m{1.5 * c, 1.5 * sn, -0.75 * sn, 0.75 * c, 12.25, -40.5};
  DrawData out;
  appendSpriteQuad(*p, 0, sprite, m, 1, Color{}, MaskSpec{}, out);
  ASSERT_EQ(out.positions.size(), 4u);
  ASSERT_EQ(out.indices.size(), 6u);
  ASSERT_EQ(out.batches.size(), 1u);
  EXPECT_EQ(out.batches[0].sheet, 0u);
  EXPECT_EQ(out.batches[0].firstIndex, 0u);
  EXPECT_EQ(out.batches[0].indexCount, 6u);
  EXPECT_EQ(out.batches[0].mask, MaskMode::None);

  const double W = sheet.width, H = sheet.height;
  const double u1 = s.x / W, v1 = s.y / H, u2 = (s.x + s.w) / W, v2 = (s.y + s.h) / H;
  // Each corner (sprite pixels, y up) with the UV it must carry: image up is world +y.
  struct Corner {
    double x, y, u, v;
  };
  const Corner corners[4] = {{-s.w * 0.5, s.h * 0.5, u1, v1},
                             {s.w * 0.5, s.h * 0.5, u2, v1},
                             {-s.w * 0.5, -s.h * 0.5, u1, v2},
                             {s.w * 0.5, -s.h * 0.5, u2, v2}};
  for (const Corner& k : corners) {
    const Vec2 w = applyAffine(m, k.x, k.y);
    int found = 0;
    for (const test::Vertex& v : test::verticesOf(out)) {
      if (std::abs(v.x - w.x) < 1e-4 && std::abs(v.y - w.y) < 1e-4) {
        ++found;
        EXPECT_FLOAT_EQ(v.u, float(k.u));
        EXPECT_FLOAT_EQ(v.v, float(k.v));
        EXPECT_EQ(v.mu, 0.f);
        EXPECT_EQ(v.mv, 0.f);
      }
    }
    EXPECT_EQ(found, 1) << "corner " << k.x << "," << k.y;
  }
  expectCounterClockwise(out);
  // Both triangles together cover the quad: |det| · w · h.
  double area = 0;
  for (size_t i = 0; i < 6; i += 3) {
    area += signedArea(test::vertexAt(out, out.indices[i]), test::vertexAt(out, out.indices[i + 1]),
                       test::vertexAt(out, out.indices[i + 2])) / 2;
  }
  EXPECT_NEAR(area, (m.a * m.d - m.b * m.c) * s.w * s.h, 1e-2);
}

TEST(RenderDrawDataQuad, MirroredMatrixStaysCounterClockwise) {
  auto p = loadDemo();
  ASSERT_TRUE(p);
  const Index sprite = spriteOf(*p, 0, "3-Hop_Antenna-1.png");
  DrawData out;
  appendSpriteQuad(*p, 0, sprite, Affine{-1, 0, 0, 1, 5, 5}, 1, Color{}, MaskSpec{}, out);    // flipped in x
  appendSpriteQuad(*p, 0, sprite, Affine{1, 0, 0, -2, 0, 0}, 1, Color{}, MaskSpec{}, out);    // flipped in y
  appendSpriteQuad(*p, 0, sprite, Affine{0, 1, -1, 0, 0, 0}, 1, Color{}, MaskSpec{}, out);    // rotated 90°
  appendSpriteQuad(*p, 0, sprite, Affine{0, 1, 1, 0, 0, 0}, 1, Color{}, MaskSpec{}, out);     // x/y swapped
  ASSERT_EQ(out.indices.size(), 24u);
  expectCounterClockwise(out);
  for (size_t i = 0; i < out.indices.size(); i += 3) {
    EXPECT_GT(signedArea(test::vertexAt(out, out.indices[i]), test::vertexAt(out, out.indices[i + 1]),
                         test::vertexAt(out, out.indices[i + 2])), 0);
  }
  EXPECT_EQ(out.batches.size(), 1u);   // same sheet, no mask: one batch
}

TEST(RenderDrawDataQuad, OddSizesUseFloatHalfSizes) {
  testing::TempDir dir;
  testing::MiniExport e;
  e.skeleton = R"(<skeletons><skeleton name="S"><nodes><read id="0" name="a"/></nodes>
    <links><link in="S" out="0"/></links></skeleton></skeletons>)";
  e.drawingAnimation = R"(<drawingAnimations><drawingAnimation name="D" spritesheet="sheet">
    <drawing node="a"><drw name="odd" frame="1" repeat="1"/></drawing></drawingAnimation></drawingAnimations>)";
  e.spriteSheets = R"(<spritesheets><spritesheet name="sheet" resolution="r" filename="sheet.png">
    <sprite name="odd" rect="3,5,15,7"/></spritesheet></spritesheets>)";
  auto loaded = e.load(dir);
  ASSERT_TRUE(loaded) << loaded.error().toString();
  const Project& p = *loaded->project;
  ASSERT_EQ(p.sheets[0].width, 64);
  DrawData out;
  appendSpriteQuad(p, 0, spriteOf(p, 0, "odd"), Affine{}, 1, Color{}, MaskSpec{}, out);
  ASSERT_EQ(out.positions.size(), 4u);
  for (const test::Vertex& v : test::verticesOf(out)) {
    EXPECT_EQ(std::abs(v.x), 7.5f);   // w·0.5, not w >> 1
    EXPECT_EQ(std::abs(v.y), 3.5f);
    EXPECT_FLOAT_EQ(v.u, v.x < 0 ? 3.f / 64 : 18.f / 64);
    EXPECT_FLOAT_EQ(v.v, v.y > 0 ? 5.f / 64 : 12.f / 64);
  }
}

TEST(RenderDrawDataQuad, ColourIsTintTimesOpacityPremultiplied) {
  auto p = loadDemo();
  ASSERT_TRUE(p);
  const Index sprite = spriteOf(*p, 0, "3-Hop_Antenna-1.png");
  struct Case {
    Color tint;
    float opacity;
    uint8_t r, g, b, a;
  };
  const Case cases[] = {
      {Color{}, 1, 255, 255, 255, 255},
      {Color{1, 0.6f, 0.2f, 0.8f}, 0.5f, 102, 61, 20, 102},   // 0.4, 0.24, 0.08, 0.4 of 255
      {Color{0.5f, 0.25f, 1, 1}, 1, 128, 64, 255, 255},      // 127.5 and 63.75 round to nearest
      {Color{1, 1, 1, 1}, 0, 0, 0, 0, 0},
      {Color{0.3f, 0.3f, 0.3f, 0.5f}, 0.5f, 19, 19, 19, 64},  // 0.075·255 = 19.1, 0.25·255 = 63.75
      {Color{2, -1, 1, 1}, 2, 255, 0, 255, 255},             // clamped to 0…1
  };
  for (const Case& c : cases) {
    DrawData out;
    appendSpriteQuad(*p, 0, sprite, Affine{}, c.opacity, c.tint, MaskSpec{}, out);
    ASSERT_EQ(out.positions.size(), 4u);
    for (const test::Vertex& v : test::verticesOf(out)) {
      EXPECT_EQ(int(v.r), int(c.r));
      EXPECT_EQ(int(v.g), int(c.g));
      EXPECT_EQ(int(v.b), int(c.b));
      EXPECT_EQ(int(v.a), int(c.a));
    }
  }
}

// ---- batching -----------------------------------------------------------------------------------

TEST(RenderDrawDataBatching, DemoIdleMergesConsecutiveDrawsOfOneSheetAndMask) {
  auto p = loadDemo();
  ASSERT_TRUE(p);
  const Index clip = p->findClip("Hop_Idle");
  ASSERT_NE(clip, kNoIndex);
  ClipPose pose(*p, clip);
  DrawDataBuilder builder(pose, DrawSettings{});
  DrawData out;
  std::string counts;
  forFrames(*p, clip, [&](double frame) {
    pose.evaluate(frame);
    builder.build(pose, out);
    // Expected batches, from the draw list alone: a new one wherever the sheet, the mask mode or
    // the matte sprite changes from the previous draw.
    size_t runs = 0, masked = 0;
    const auto draws = pose.draws();
    for (size_t i = 0; i < draws.size(); ++i) {
      masked += draws[i].mask != MaskMode::None;
      if (i == 0 || draws[i].sheet != draws[i - 1].sheet || draws[i].mask != draws[i - 1].mask ||
          draws[i].matteSprite != draws[i - 1].matteSprite) {
        ++runs;
      }
    }
    EXPECT_EQ(out.batches.size(), runs) << "frame " << frame;
    // Batches tile the index buffer in order, and each holds its draws' triangles.
    const auto spans = drawSpans(pose, builder.settings().step);
    size_t next = 0, drawIndex = 0;
    for (const RenderBatch& b : out.batches) {
      EXPECT_EQ(b.firstIndex, next);
      size_t expected = 0;
      const DrawItem& first = draws[drawIndex];
      while (drawIndex < draws.size() && draws[drawIndex].sheet == first.sheet && draws[drawIndex].mask == first.mask &&
             draws[drawIndex].matteSprite == first.matteSprite) {
        expected += spans[drawIndex++].indexCount;
      }
      EXPECT_EQ(b.indexCount, expected);
      EXPECT_EQ(b.mask, first.mask);
      next += b.indexCount;
    }
    EXPECT_EQ(next, out.indices.size());
    if (frame == 1) {
      // Hop_Mouth (cutter) and Hop_Belly_Pattern (inverse cutter) sit between unmasked runs of the
      // one sheet: 1 + 2 × masked draws.
      EXPECT_EQ(masked, 2u);
      EXPECT_EQ(out.batches.size(), 1 + 2 * masked);
      EXPECT_LT(out.batches.size(), draws.size());
    }
    counts += " " + std::to_string(out.batches.size());
  });
  std::printf("[ RenderDrawData ] Hop_Idle batches per frame (0 … length+2, half frames):%s\n", counts.c_str());
}

TEST(RenderDrawDataBatching, DifferentMaskSheetOrMatteStartsABatch) {
  auto p = loadDemo();
  ASSERT_TRUE(p);
  const Index body = spriteOf(*p, 0, "3-Hop_Antenna-1.png");
  const Index matteA = spriteOf(*p, 0, "5-Hop_Mouth_Mask-1.png");
  const Index matteB = spriteOf(*p, 0, "11-Hop_Belly_Window-1.png");
  const Index bodySd = spriteOf(*p, 1, "3-Hop_Antenna-1.png");
  ASSERT_NE(body, kNoIndex);
  ASSERT_NE(matteA, kNoIndex);
  ASSERT_NE(matteB, kNoIndex);
  ASSERT_NE(bodySd, kNoIndex);
  const MaskSpec none;
  const MaskSpec cutA{MaskMode::Cutter, matteA, Affine{1, 0, 0, 1, 3, 4}};
  const MaskSpec cutAMoved{MaskMode::Cutter, matteA, Affine{2, 0, 0, 2, -30, 8}};
  const MaskSpec cutB{MaskMode::Cutter, matteB, Affine{}};
  const MaskSpec invB{MaskMode::InverseCutter, matteB, Affine{}};
  DrawData out;
  auto add = [&](Index sheet, Index sprite, const MaskSpec& m) {
    appendSpriteQuad(*p, sheet, sprite, Affine{1, 0, 0, 1, 10, 20}, 1, Color{}, m, out);
  };
  add(0, body, none);
  add(0, body, none);   // merged
  EXPECT_EQ(out.batches.size(), 1u);
  EXPECT_EQ(out.batches[0].indexCount, 12u);
  add(0, body, cutA);   // mask differs
  EXPECT_EQ(out.batches.size(), 2u);
  add(0, body, cutAMoved);   // same matte sprite moved: the matte UVs differ, the batch does not
  EXPECT_EQ(out.batches.size(), 2u);
  add(0, body, cutB);   // other matte sprite
  EXPECT_EQ(out.batches.size(), 3u);
  add(0, body, invB);   // other mode
  EXPECT_EQ(out.batches.size(), 4u);
  add(0, body, none);
  EXPECT_EQ(out.batches.size(), 5u);
  add(1, bodySd, none);   // other sheet
  EXPECT_EQ(out.batches.size(), 6u);
  const MaskMode modes[] = {MaskMode::None, MaskMode::Cutter, MaskMode::Cutter, MaskMode::InverseCutter,
                            MaskMode::None, MaskMode::None};
  const uint32_t sizes[] = {12, 12, 6, 6, 6, 6};
  uint32_t first = 0;
  for (size_t i = 0; i < out.batches.size(); ++i) {
    EXPECT_EQ(out.batches[i].mask, modes[i]) << i;
    EXPECT_EQ(out.batches[i].firstIndex, first) << i;
    EXPECT_EQ(out.batches[i].indexCount, sizes[i]) << i;
    first += sizes[i];
  }
  EXPECT_EQ(out.batches[5].sheet, 1u);
  EXPECT_EQ(out.batches[1].matteSheet, 0u);
  EXPECT_EQ(out.batches[0].matteSheet, kNoIndex);
}

// ---- masks ------------------------------------------------------------------------------------

TEST(RenderDrawDataMask, MatteUvIsTheMatteCentreAtTheMatteOriginAndMatteRectIsItsRect) {
  auto p = loadDemo();
  ASSERT_TRUE(p);
  const Index body = spriteOf(*p, 0, "3-Hop_Antenna-1.png");
  const Index matte = spriteOf(*p, 0, "5-Hop_Mouth_Mask-1.png");
  const Sprite& s = p->sprites[body];
  const Sprite& ms = p->sprites[matte];
  const double W = p->sheets[0].width, H = p->sheets[0].height;
  const Affine matteMatrix{0.8, 0.6, -1.2, 1.6, 33, -21};   // rotated, scaled, moved
  // Put the drawing's top-left corner on the matte sprite's origin.
  const Vec2 origin = applyAffine(matteMatrix, 0, 0);
  const Affine m{1, 0, 0, 1, origin.x + s.w * 0.5, origin.y - s.h * 0.5};
  DrawData out;
  appendSpriteQuad(*p, 0, body, m, 1, Color{}, MaskSpec{MaskMode::Cutter, matte, matteMatrix}, out);
  ASSERT_EQ(out.batches.size(), 1u);
  const RenderBatch& b = out.batches[0];
  EXPECT_EQ(b.mask, MaskMode::Cutter);
  EXPECT_EQ(b.matteSheet, 0u);
  EXPECT_FLOAT_EQ(b.matteRect[0], float(ms.x / W));
  EXPECT_FLOAT_EQ(b.matteRect[1], float(ms.y / H));
  EXPECT_FLOAT_EQ(b.matteRect[2], float((ms.x + ms.w) / W));
  EXPECT_FLOAT_EQ(b.matteRect[3], float((ms.y + ms.h) / H));
  const double uc = (ms.x + ms.w * 0.5) / W, vc = (ms.y + ms.h * 0.5) / H;
  const Affine inv = inverseAffine(matteMatrix);
  int atOrigin = 0;
  for (const test::Vertex& v : test::verticesOf(out)) {
    if (std::abs(v.x - origin.x) < 1e-4 && std::abs(v.y - origin.y) < 1e-4) {
      ++atOrigin;
      EXPECT_NEAR(v.mu, uc, 1e-6);
      EXPECT_NEAR(v.mv, vc, 1e-6);
    }
    // Every vertex: (u_c + m.x/W, v_c − m.y/H) with m the vertex in matte sprite pixels.
    const Vec2 mp = applyAffine(inv, v.x, v.y);
    EXPECT_NEAR(v.mu, uc + mp.x / W, 1e-5);
    EXPECT_NEAR(v.mv, vc - mp.y / H, 1e-5);
  }
  EXPECT_EQ(atOrigin, 1);
  // The matte sprite's own corners map onto its UV rect: its top-left corner (−w/2, +h/2) onto (u0, v0).
  const Vec2 tl = applyAffine(matteMatrix, -ms.w * 0.5, ms.h * 0.5);
  DrawData out2;
  appendSpriteQuad(*p, 0, body, Affine{1, 0, 0, 1, tl.x + s.w * 0.5, tl.y - s.h * 0.5}, 1, Color{},
                   MaskSpec{MaskMode::InverseCutter, matte, matteMatrix}, out2);
  for (const test::Vertex& v : test::verticesOf(out2)) {
    if (std::abs(v.x - tl.x) < 1e-4 && std::abs(v.y - tl.y) < 1e-4) {
      EXPECT_NEAR(v.mu, b.matteRect[0], 1e-6);
      EXPECT_NEAR(v.mv, b.matteRect[1], 1e-6);
    }
  }
}

TEST(RenderDrawDataMask, DemoMouthIsCutAndBellyPatternInverseCut) {
  auto p = loadDemo();
  ASSERT_TRUE(p);
  const Index clip = p->findClip("Hop_Idle");
  ClipPose pose(*p, clip);
  DrawDataBuilder builder(pose, DrawSettings{});
  DrawData out;
  pose.evaluate(1);
  builder.build(pose, out);
  const auto spans = drawSpans(pose, builder.settings().step);
  int seen = 0;
  for (size_t i = 0; i < pose.draws().size(); ++i) {
    const DrawItem& d = pose.draws()[i];
    const std::string name = nodeName(*p, d);
    if (name != "Hop_Mouth" && name != "Hop_Belly_Pattern") continue;
    ++seen;
    ASSERT_EQ(d.mask, name == "Hop_Mouth" ? MaskMode::Cutter : MaskMode::InverseCutter);
    // Its batch: the one whose index range holds the draw's first triangle.
    const uint32_t firstTriangleIndex = [&] {
      uint32_t n = 0;
      for (size_t k = 0; k < i; ++k) n += static_cast<uint32_t>(spans[k].indexCount);
      return n;
    }();
    const RenderBatch* batch = nullptr;
    for (const RenderBatch& b : out.batches) {
      if (b.firstIndex <= firstTriangleIndex && firstTriangleIndex < b.firstIndex + b.indexCount) batch = &b;
    }
    ASSERT_NE(batch, nullptr);
    EXPECT_EQ(batch->mask, d.mask);
    EXPECT_EQ(batch->matteSheet, d.sheet);
    const Sprite& ms = p->sprites[d.matteSprite];
    const double W = p->sheets[d.sheet].width, H = p->sheets[d.sheet].height;
    EXPECT_FLOAT_EQ(batch->matteRect[0], float(ms.x / W));
    EXPECT_FLOAT_EQ(batch->matteRect[1], float(ms.y / H));
    EXPECT_FLOAT_EQ(batch->matteRect[2], float((ms.x + ms.w) / W));
    EXPECT_FLOAT_EQ(batch->matteRect[3], float((ms.y + ms.h) / H));
    // The matte UVs of the draw's vertices.
    const Affine inv = inverseAffine(d.matteMatrix);
    const double uc = (ms.x + ms.w * 0.5) / W, vc = (ms.y + ms.h * 0.5) / H;
    for (size_t k = 0; k < spans[i].vertexCount; ++k) {
      const test::Vertex& v = test::vertexAt(out, spans[i].firstVertex + k);
      const Vec2 mp = applyAffine(inv, v.x, v.y);
      EXPECT_NEAR(v.mu, uc + mp.x / W, 1e-5);
      EXPECT_NEAR(v.mv, vc - mp.y / H, 1e-5);
    }
  }
  EXPECT_EQ(seen, 2);
}

TEST(RenderDrawDataMask, MeshMatteUvsComeFromUnskinnedPositions) {
  auto p = loadDemo();
  ASSERT_TRUE(p);
  const Index body = spriteOf(*p, 0, "3-Hop_Antenna-1.png");
  const Index matte = spriteOf(*p, 0, "11-Hop_Belly_Window-1.png");
  const Sprite& s = p->sprites[body];
  const MeshGrid grid = meshGrid(s.w, s.h, 4);
  DrawItem d{};
  d.matrix = Affine{1, 0, 0, 1, 4, -6};
  d.sprite = body;
  std::vector<Vec2> rest(size_t(grid.cols * grid.rows)), skinned;
  gridVertices(d, s, grid, rest);
  for (const Vec2& v : rest) skinned.push_back({v.x + 0.5 * v.y, v.y + 25});   // some deformation
  const MaskSpec mask{MaskMode::InverseCutter, matte, Affine{1, 0, 0, 1, 2, 3}};
  DrawData meshOut, restOut;
  appendSpriteMesh(*p, 0, body, grid, skinned, rest, 1, Color{}, mask, meshOut);
  appendSpriteMesh(*p, 0, body, grid, rest, rest, 1, Color{}, mask, restOut);
  ASSERT_EQ(meshOut.positions.size(), rest.size());
  ASSERT_EQ(meshOut.indices.size(), size_t(6 * (grid.cols - 1) * (grid.rows - 1)));
  for (size_t i = 0; i < rest.size(); ++i) {
    EXPECT_FLOAT_EQ(test::vertexAt(meshOut, i).x, float(skinned[i].x));
    EXPECT_FLOAT_EQ(test::vertexAt(meshOut, i).y, float(skinned[i].y));
    EXPECT_EQ(test::vertexAt(meshOut, i).mu, test::vertexAt(restOut, i).mu);
    EXPECT_EQ(test::vertexAt(meshOut, i).mv, test::vertexAt(restOut, i).mv);
    EXPECT_EQ(test::vertexAt(meshOut, i).u, test::vertexAt(restOut, i).u);
    EXPECT_EQ(test::vertexAt(meshOut, i).v, test::vertexAt(restOut, i).v);
  }
  // UVs are interpolated over the rect like the grid, row-major from the top-left.
  const double W = p->sheets[0].width, H = p->sheets[0].height;
  for (int r = 0; r < grid.rows; ++r) {
    for (int c = 0; c < grid.cols; ++c) {
      const test::Vertex& v = test::vertexAt(restOut, size_t(r * grid.cols + c));
      EXPECT_NEAR(v.u, (s.x + s.w * double(c) / (grid.cols - 1)) / W, 1e-6);
      EXPECT_NEAR(v.v, (s.y + s.h * double(r) / (grid.rows - 1)) / H, 1e-6);
    }
  }
  expectCounterClockwise(restOut);
  // A mirrored rest grid is wound the other way, so it stays counter-clockwise.
  d.matrix = Affine{-1, 0, 0, 1, 0, 0};
  gridVertices(d, s, grid, rest);
  DrawData mirrored;
  appendSpriteMesh(*p, 0, body, grid, rest, rest, 1, Color{}, MaskSpec{}, mirrored);
  expectCounterClockwise(mirrored);
}

TEST(RenderDrawDataMask, CutterWithoutMatteCutsNothingAndInverseCutterHides) {
  auto p = loadDemo();
  ASSERT_TRUE(p);
  const Index body = spriteOf(*p, 0, "3-Hop_Antenna-1.png");
  DrawData out;
  appendSpriteQuad(*p, 0, body, Affine{}, 1, Color{}, MaskSpec{MaskMode::Cutter, kNoIndex, Affine{}}, out);
  ASSERT_EQ(out.batches.size(), 1u);
  EXPECT_EQ(out.batches[0].mask, MaskMode::None);
  appendSpriteQuad(*p, 0, body, Affine{}, 1, Color{}, MaskSpec{MaskMode::InverseCutter, kNoIndex, Affine{}}, out);
  EXPECT_EQ(out.positions.size(), 4u);
  EXPECT_EQ(out.indices.size(), 6u);
  // Invalid sheet or sprite indices append nothing.
  appendSpriteQuad(*p, kNoIndex, body, Affine{}, 1, Color{}, MaskSpec{}, out);
  appendSpriteQuad(*p, 0, kNoIndex, Affine{}, 1, Color{}, MaskSpec{}, out);
  EXPECT_EQ(out.positions.size(), 4u);
}

// ---- deformation --------------------------------------------------------------------------------

// For every deformed draw of every frame of every clip: the builder's vertices equal
// skinVertices (floats) and their UVs span the drawn sprite. `relook`, when given, changes the
// pose's looks after the builder was made for them, so that draws show sprites the builder's plans
// are not for.
void expectDeformedDrawsMatchSkinVertices(const Project& p, int32_t step, size_t& deformedDraws,
                                          const std::function<void(ClipPose&)>& relook = {}) {
  double worstFloatAll = 0;
  for (Index clip = 0; clip < p.clips.size(); ++clip) {
    ClipPose pose(p, clip);
    DrawDataBuilder builder(pose, DrawSettings{step, Color{}, false});
    const DeformWeights weights(pose, step);
    if (relook) relook(pose);
    DrawData out;
    std::vector<Vec2> expected;
    std::vector<VertexWeight> fallback;
    double worstFloat = 0;
    forFrames(p, clip, [&](double frame) {
      pose.evaluate(frame);
      builder.build(pose, out);
      const auto spans = drawSpans(pose, step);
      ASSERT_EQ(spans.empty() ? 0 : spans.back().firstVertex + spans.back().vertexCount, out.positions.size());
      for (size_t i = 0; i < pose.draws().size(); ++i) {
        const DrawItem& d = pose.draws()[i];
        if (d.bones.count == 0) continue;
        ++deformedDraws;
        const Sprite& s = p.sprites[d.sprite];
        const MeshGrid grid = meshGrid(s.w, s.h, step);
        ASSERT_EQ(grid.cols, spans[i].grid.cols);
        const size_t n = spans[i].vertexCount;
        std::span<const VertexWeight> w = weights.weightsFor(pose, d);
        if (w.size() != n) {
          fallback.resize(n);
          computeWeights(pose, d, grid, fallback);
          w = fallback;
        }
        expected.resize(n);
        skinVertices(pose, d, grid, w, expected);
        for (size_t k = 0; k < n; ++k) {
          const test::Vertex& v = test::vertexAt(out, spans[i].firstVertex + k);
          const double tol = 1e-4 * std::max(1.0, std::abs(expected[k].x) + std::abs(expected[k].y)) / 8;
          worstFloat = std::max({worstFloat, std::abs(v.x - expected[k].x), std::abs(v.y - expected[k].y)});
          ASSERT_NEAR(v.x, expected[k].x, std::max(tol, 1e-4)) << nodeName(p, d) << " frame " << frame << " vertex " << k;
          ASSERT_NEAR(v.y, expected[k].y, std::max(tol, 1e-4)) << nodeName(p, d) << " frame " << frame << " vertex " << k;
        }
        // UVs span the sprite rect: the grid's corners carry the rect's corners.
        const double W = p.sheets[d.sheet].width, H = p.sheets[d.sheet].height;
        const test::Vertex& tl = test::vertexAt(out, spans[i].firstVertex);
        const test::Vertex& br = test::vertexAt(out, spans[i].firstVertex + n - 1);
        EXPECT_FLOAT_EQ(tl.u, float(s.x / W));
        EXPECT_FLOAT_EQ(tl.v, float(s.y / H));
        EXPECT_FLOAT_EQ(br.u, float((s.x + s.w) / W));
        EXPECT_FLOAT_EQ(br.v, float((s.y + s.h) / H));
      }
    });
    worstFloatAll = std::max(worstFloatAll, worstFloat);
  }
  std::printf("[ RenderDrawData ] step %d, %zu deformed draws: max |builder − skinVertices| %.3g (float "
              "vertices)\n",
              step, deformedDraws, worstFloatAll);
}

TEST(RenderDrawDataDeform, DemoAntennaVerticesEqualSkinVertices) {
  auto p = loadDemo();
  ASSERT_TRUE(p);
  for (int32_t step : {20, 4, 1}) {
    size_t deformed = 0;
    expectDeformedDrawsMatchSkinVertices(*p, step, deformed);
    EXPECT_GT(deformed, 0u) << "the demo's antenna is deformed";
  }
  // The antenna is the deformed draw, and it actually moves away from its rest grid.
  const Index clip = p->findClip("Hop_Idle");
  ClipPose pose(*p, clip);
  DrawDataBuilder builder(pose, DrawSettings{20, Color{}, true});
  DrawData out;
  double maxMove = 0;
  forFrames(*p, clip, [&](double frame) {
    pose.evaluate(frame);
    builder.build(pose, out);
    for (const SkinnedDraw& sd : out.skinned) {
      EXPECT_EQ(nodeName(*p, pose.draws()[sd.draw]), "Hop_Antenna");
      for (uint32_t k = 0; k < sd.vertexCount; ++k) {
        const test::Vertex& v = test::vertexAt(out, sd.firstVertex + k);
        const VertexInfluence& inf = out.influences[sd.firstInfluence + k];
        maxMove = std::max(maxMove, std::hypot(double(v.x) - inf.restX, double(v.y) - inf.restY));
      }
    }
  });
  EXPECT_GT(maxMove, 1.0);
}

// A pose whose looks changed after its builder was made (here its resolution: the builder planned
// the hd antenna, the pose shows the sd one, from another sheet) is drawn through a plan made on the
// spot: skinVertices' vertices, with the sd sprite's UVs (the hd plan's would fail the UV checks).
TEST(RenderDrawDataDeform, DrawsOutsideTheBuildersPlansArePlannedOnTheSpot) {
  auto p = loadDemo();
  ASSERT_TRUE(p);
  for (int32_t step : {20, 4}) {
    size_t deformed = 0;
    expectDeformedDrawsMatchSkinVertices(*p, step, deformed, [](ClipPose& pose) {
      ASSERT_TRUE(pose.setResolution("sd"));
      ASSERT_EQ(pose.project().str(pose.project().sheets[pose.sheetOfPlay(0)].resolution), "sd");
    });
    EXPECT_GT(deformed, 0u) << "step " << step;
  }
}

TEST(RenderDrawDataDeform, SamplesVerticesEqualSkinVertices) {
  const auto samples = deformedSamples();
  if (samples.empty()) GTEST_SKIP() << "../shared/samples not found";
  for (const auto& [name, p] : samples) {
    ASSERT_TRUE(p) << name;
    size_t deformed = 0;
    expectDeformedDrawsMatchSkinVertices(*p, 20, deformed);
    EXPECT_GT(deformed, 0u) << name;
  }
}

// The builder at step 4 against `hrt pose` (report::poseReport) and, where present, against the
// conformance meshes the SDK computed.
TEST(RenderDrawDataDeform, WishlingIdleMeshesEqualPoseReportAndConformance) {
  auto p = loadWishling();
  SKIP_WITHOUT_SAMPLES(p);
  const Index clip = p->findClip("Wishling_Idle");
  ASSERT_NE(clip, kNoIndex);
  report::PoseReportOptions options;
  options.exportName = "wishling";
  auto text = report::poseReport(*p, clip, options);
  ASSERT_TRUE(text) << text.error().toString();
  const json report = json::parse(*text);
  json conformance;
  const fs::path conf = conformanceDir() / "wishling" / "Wishling_Idle.json";
  if (fs::exists(conf)) {
    std::ifstream in(conf);
    conformance = json::parse(in);
  }

  ClipPose pose(*p, clip);
  DrawDataBuilder builder(pose, DrawSettings{4, Color{}, true});
  DrawData out;
  size_t meshes = 0, conformanceMeshes = 0;
  double worstReport = 0, worstConformance = 0;
  for (size_t fi = 0; fi < report["frames"].size(); ++fi) {
    const json& frame = report["frames"][fi];
    pose.evaluate(frame["frame"].get<double>());
    builder.build(pose, out);
    const json& draws = frame["draws"];
    ASSERT_EQ(draws.size(), pose.draws().size());
    const json* confDraws = nullptr;
    if (!conformance.is_null()) {
      for (const json& cf : conformance["frames"]) {
        if (cf["frame"].get<double>() == frame["frame"].get<double>()) confDraws = &cf["draws"];
      }
    }
    size_t skinnedIndex = 0;
    for (size_t i = 0; i < draws.size(); ++i) {
      const json& mesh = draws[i]["mesh"];
      if (mesh.is_null()) continue;
      ASSERT_LT(skinnedIndex, out.skinned.size());
      const SkinnedDraw& sd = out.skinned[skinnedIndex++];
      ASSERT_EQ(sd.draw, i);
      const json& xy = mesh["xy"];
      ASSERT_EQ(xy.size(), 2 * size_t(sd.vertexCount));
      ++meshes;
      for (uint32_t k = 0; k < sd.vertexCount; ++k) {
        const test::Vertex& v = test::vertexAt(out, sd.firstVertex + k);
        const double ex = xy[2 * k].get<double>(), ey = xy[2 * k + 1].get<double>();
        worstReport = std::max({worstReport, std::abs(v.x - ex), std::abs(v.y - ey)});
        ASSERT_NEAR(v.x, ex, 1e-4) << draws[i]["node"] << " frame " << frame["frame"] << " vertex " << k;
        ASSERT_NEAR(v.y, ey, 1e-4) << draws[i]["node"] << " frame " << frame["frame"] << " vertex " << k;
      }
      if (confDraws && i < confDraws->size() && (*confDraws)[i]["node"] == draws[i]["node"] &&
          !(*confDraws)[i]["mesh"].is_null()) {
        const json& cxy = (*confDraws)[i]["mesh"]["xy"];
        if (cxy.size() != xy.size()) continue;
        ++conformanceMeshes;
        for (uint32_t k = 0; k < sd.vertexCount; ++k) {
          const test::Vertex& v = test::vertexAt(out, sd.firstVertex + k);
          const double ex = cxy[2 * k].get<double>(), ey = cxy[2 * k + 1].get<double>();
          worstConformance = std::max({worstConformance, std::abs(v.x - ex), std::abs(v.y - ey)});
          EXPECT_NEAR(v.x, ex, 1e-2) << draws[i]["node"] << " frame " << frame["frame"];
          EXPECT_NEAR(v.y, ey, 1e-2) << draws[i]["node"] << " frame " << frame["frame"];
        }
      }
    }
    EXPECT_EQ(skinnedIndex, out.skinned.size());
  }
  EXPECT_GT(meshes, 0u);
  if (!conformance.is_null()) {
    EXPECT_GT(conformanceMeshes, 0u);
  }
  std::printf("[ RenderDrawData ] Wishling_Idle step 4: %zu meshes, max |Δ| %.3g vs hrt pose; %zu conformance "
              "meshes, max |Δ| %.3g\n",
              meshes, worstReport, conformanceMeshes, worstConformance);
}

// ---- GPU skinning data ----------------------------------------------------------------------

void expectGpuSkinningReproducesCpu(const Project& p, int32_t step, size_t& checked) {
  for (Index clip = 0; clip < p.clips.size(); ++clip) {
    ClipPose pose(p, clip);
    DrawDataBuilder builder(pose, DrawSettings{step, Color{}, true});
    DrawDataBuilder cpuOnly(pose, DrawSettings{step, Color{}, false});
    DrawData out, cpu;
    forFrames(p, clip, [&](double frame) {
      pose.evaluate(frame);
      builder.build(pose, out);
      cpuOnly.build(pose, cpu);
      EXPECT_TRUE(cpu.skinned.empty() && cpu.boneMatrices.empty() && cpu.influences.empty());
      ASSERT_EQ(cpu.positions.size(), out.positions.size());
      size_t deformed = 0;
      for (const DrawItem& d : pose.draws()) deformed += d.bones.count > 0;
      ASSERT_EQ(out.skinned.size(), deformed);
      uint32_t nextMatrix = 0, nextInfluence = 0;
      for (const SkinnedDraw& sd : out.skinned) {
        const DrawItem& d = pose.draws()[sd.draw];
        ASSERT_GT(d.bones.count, 0u);
        EXPECT_EQ(sd.firstMatrix, nextMatrix);
        EXPECT_EQ(sd.firstInfluence, nextInfluence);
        EXPECT_EQ(sd.matrixCount, 1 + 3 * d.bones.count);
        nextMatrix += sd.matrixCount;
        nextInfluence += sd.vertexCount;
        const Affine& id = out.boneMatrices[sd.firstMatrix];
        EXPECT_TRUE(id.a == 1 && id.b == 0 && id.c == 0 && id.d == 1 && id.tx == 0 && id.ty == 0);
        for (uint32_t k = 0; k < d.bones.count; ++k) {
          const BoneMatrices m = boneMatrices(pose.bones()[pose.boneIndices()[d.bones.first + k]]);
          const Affine& pre = out.boneMatrices[sd.firstMatrix + 1 + 3 * k];
          const Affine& post = out.boneMatrices[sd.firstMatrix + 3 + 3 * k];
          EXPECT_EQ(pre.a, m.pre.a);
          EXPECT_EQ(pre.tx, m.pre.tx);
          EXPECT_EQ(post.ty, m.post.ty);
        }
        for (uint32_t k = 0; k < sd.vertexCount; ++k) {
          const VertexInfluence& inf = out.influences[sd.firstInfluence + k];
          const test::Vertex& v = test::vertexAt(out, sd.firstVertex + k);
          EXPECT_EQ(v.x, test::vertexAt(cpu, sd.firstVertex + k).x);
          EXPECT_EQ(v.y, test::vertexAt(cpu, sd.firstVertex + k).y);
          double x = 0, y = 0;
          for (int j = 0; j < 2; ++j) {
            ASSERT_LT(inf.slot[j], sd.matrixCount);
            const Affine& m = out.boneMatrices[sd.firstMatrix + inf.slot[j]];
            x += inf.weight[j] * (m.a * inf.restX + m.c * inf.restY + m.tx);
            y += inf.weight[j] * (m.b * inf.restX + m.d * inf.restY + m.ty);
          }
          const double tol = 2e-3 * std::max(1.0, std::abs(double(v.x)) + std::abs(double(v.y))) / 100;
          ASSERT_NEAR(x, v.x, std::max(tol, 1e-3)) << nodeName(p, d) << " frame " << frame << " vertex " << k;
          ASSERT_NEAR(y, v.y, std::max(tol, 1e-3)) << nodeName(p, d) << " frame " << frame << " vertex " << k;
          EXPECT_NEAR(inf.weight[0] + inf.weight[1], 1.0, 1e-6);
          ++checked;
        }
      }
      EXPECT_EQ(out.boneMatrices.size(), nextMatrix);
      EXPECT_EQ(out.influences.size(), nextInfluence);
    });
  }
}

TEST(RenderDrawDataGpuSkinning, DemoInfluencesReproduceCpuVertices) {
  auto p = loadDemo();
  ASSERT_TRUE(p);
  size_t checked = 0;
  expectGpuSkinningReproducesCpu(*p, 20, checked);
  expectGpuSkinningReproducesCpu(*p, 3, checked);
  EXPECT_GT(checked, 0u);
}

TEST(RenderDrawDataGpuSkinning, SamplesInfluencesReproduceCpuVertices) {
  const auto samples = deformedSamples();
  if (samples.empty()) GTEST_SKIP() << "../shared/samples not found";
  for (const auto& [name, p] : samples) {
    ASSERT_TRUE(p) << name;
    size_t checked = 0;
    expectGpuSkinningReproducesCpu(*p, 20, checked);
    EXPECT_GT(checked, 0u) << name;
  }
}

// ---- buffer reuse -------------------------------------------------------------------------------

void expectStableCapacities(const Project& p, bool gpu) {
  for (Index clip = 0; clip < p.clips.size(); ++clip) {
    ClipPose pose(p, clip);
    DrawDataBuilder builder(pose, DrawSettings{20, Color{}, gpu});
    DrawData out;
    forFrames(p, clip, [&](double f) {   // warm-up
      pose.evaluate(f);
      builder.build(pose, out);
    });
    const size_t cv = out.positions.capacity(), cl = out.uvs.capacity(), cc = out.colors.capacity(), cmc = out.matteCoords.capacity();
    const size_t ci = out.indices.capacity(), cb = out.batches.capacity(), ck = out.keys.capacity();
    const size_t cs = out.skinned.capacity(), cm = out.boneMatrices.capacity(), cn = out.influences.capacity();
    const auto* pv = out.positions.data();
    const auto* pi = out.indices.data();
    forFrames(p, clip, [&](double f) {
      pose.evaluate(f);
      builder.build(pose, out);
      EXPECT_EQ(out.positions.capacity(), cv);
      EXPECT_EQ(out.uvs.capacity(), cl);
      EXPECT_EQ(out.colors.capacity(), cc);
      EXPECT_EQ(out.matteCoords.capacity(), cmc);
      EXPECT_EQ(out.indices.capacity(), ci);
      EXPECT_EQ(out.batches.capacity(), cb);
      EXPECT_EQ(out.keys.capacity(), ck);
      EXPECT_EQ(out.skinned.capacity(), cs);
      EXPECT_EQ(out.boneMatrices.capacity(), cm);
      EXPECT_EQ(out.influences.capacity(), cn);
    });
    EXPECT_EQ(out.positions.data(), pv) << p.str(p.clips[clip].name);
    EXPECT_EQ(out.indices.data(), pi) << p.str(p.clips[clip].name);
  }
}

TEST(RenderDrawDataAllocation, DemoCapacitiesStayTheSameAfterWarmUp) {
  auto p = loadDemo();
  ASSERT_TRUE(p);
  expectStableCapacities(*p, false);
  expectStableCapacities(*p, true);
}

TEST(RenderDrawDataAllocation, SamplesCapacitiesStayTheSameAfterWarmUp) {
  const auto samples = deformedSamples();
  if (samples.empty()) GTEST_SKIP() << "../shared/samples not found";
  for (const auto& [name, p] : samples) {
    ASSERT_TRUE(p) << name;
    expectStableCapacities(*p, true);
  }
}

// ---- timing (informational) -------------------------------------------------------------------

TEST(RenderDrawDataTiming, WishlingIdleStep20) {
  auto p = loadWishling();
  SKIP_WITHOUT_SAMPLES(p);
  const Index clip = p->findClip("Wishling_Idle");
  ClipPose pose(*p, clip);
  const double length = p->clips[clip].length;
  std::vector<ClipPose> frames;
  for (double f = 1; f <= length; f += 1) {
    frames.push_back(pose);
    frames.back().evaluate(f);
  }
  for (bool gpu : {false, true}) {
    DrawDataBuilder builder(pose, DrawSettings{20, Color{}, gpu});
    DrawData out;
    for (const ClipPose& f : frames) builder.build(f, out);   // warm-up
    size_t vertices = 0, builds = 0;
    const auto start = std::chrono::steady_clock::now();
    double elapsed = 0;
    do {
      for (const ClipPose& f : frames) {
        builder.build(f, out);
        vertices += out.positions.size();
        ++builds;
      }
      elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    } while (elapsed < 0.2);
    std::printf("[ RenderDrawData ] Wishling_Idle step 20%s: %.1f µs per frame, %.1f ns per vertex "
                "(%zu vertices per frame)\n",
                gpu ? " + GPU skinning data" : "", elapsed * 1e6 / double(builds),
                elapsed * 1e9 / double(vertices), vertices / builds);
  }
  // For comparison: the per-vertex skinVertices path the builder replaces.
  DeformWeights weights(pose, 20);
  std::vector<Vec2> mesh;
  size_t vertices = 0, builds = 0;
  const auto start = std::chrono::steady_clock::now();
  double elapsed = 0;
  do {
    for (const ClipPose& f : frames) {
      for (const DrawItem& d : f.draws()) {
        auto w = weights.weightsFor(f, d);
        if (w.empty()) continue;
        const Sprite& s = p->sprites[d.sprite];
        mesh.resize(w.size());
        skinVertices(f, d, meshGrid(s.w, s.h, 20), w, mesh);
        vertices += w.size();
      }
      ++builds;
    }
    elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  } while (elapsed < 0.2);
  std::printf("[ RenderDrawData ] (skinVertices alone, deformed draws only: %.1f µs per frame, %.1f ns per "
              "skinned vertex)\n",
              elapsed * 1e6 / double(builds), elapsed * 1e9 / double(vertices));
}

}  // namespace
}  // namespace hrt
