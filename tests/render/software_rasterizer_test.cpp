// Software rasteriser: fill rule, bilinear sampling, clamp-to-edge, premultiplied blending, matte
// sampling, determinism, guard-band clipping, and the view transform.
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <random>
#include <vector>

#include "hrt/render.hpp"
#include "support/vertex_view.hpp"

namespace hrt {
namespace {

using Rgba = std::array<uint8_t, 4>;

RasterImage solidImage(int32_t w, int32_t h, Rgba c) {
  RasterImage img{w, h, std::vector<uint8_t>(static_cast<size_t>(w) * static_cast<size_t>(h) * 4)};
  for (size_t i = 0; i < img.rgba.size(); i += 4) {
    for (size_t k = 0; k < 4; ++k) img.rgba[i + k] = c[k];
  }
  return img;
}

Rgba pixel(const RasterImage& img, int32_t x, int32_t y) {
  const size_t at = (static_cast<size_t>(y) * static_cast<size_t>(img.width) + static_cast<size_t>(x)) * 4;
  return {img.rgba[at], img.rgba[at + 1], img.rgba[at + 2], img.rgba[at + 3]};
}

void setPixel(RasterImage& img, int32_t x, int32_t y, Rgba c) {
  const size_t at = (static_cast<size_t>(y) * static_cast<size_t>(img.width) + static_cast<size_t>(x)) * 4;
  for (size_t k = 0; k < 4; ++k) img.rgba[at + k] = c[k];
}

test::Vertex vertex(float x, float y, float u, float v, Rgba c = {255, 255, 255, 255}, float mu = 0, float mv = 0) {
  test::Vertex r{};
  r.x = x;
  r.y = y;
  r.u = u;
  r.v = v;
  r.mu = mu;
  r.mv = mv;
  r.r = c[0];
  r.g = c[1];
  r.b = c[2];
  r.a = c[3];
  return r;
}

RenderBatch batch(uint32_t first, uint32_t count, Index sheet = 0, MaskMode mask = MaskMode::None,
                  std::array<float, 4> matteRect = {0, 0, 1, 1}) {
  RenderBatch b{};
  b.sheet = sheet;
  b.firstIndex = first;
  b.indexCount = count;
  b.mask = mask;
  b.matteSheet = sheet;
  for (size_t k = 0; k < 4; ++k) b.matteRect[k] = matteRect[k];
  return b;
}

// Appends an axis-aligned quad (x0, y0)–(x1, y1) as two triangles sharing the diagonal, with UVs
// (u0, v0) at (x0, y0) and (u1, v1) at (x1, y1), to the last batch (a new one if there is none).
struct QuadSpec {
  float x0, y0, x1, y1;
  float u0 = 0, v0 = 0, u1 = 1, v1 = 1;
  Rgba colour{255, 255, 255, 255};
  float mu = 0, mv = 0;   // constant matte UV
};

void addQuad(DrawData& data, const QuadSpec& q) {
  const auto base = static_cast<uint32_t>(data.positions.size());
  test::pushVertex(data, vertex(q.x0, q.y0, q.u0, q.v0, q.colour, q.mu, q.mv));
  test::pushVertex(data, vertex(q.x1, q.y0, q.u1, q.v0, q.colour, q.mu, q.mv));
  test::pushVertex(data, vertex(q.x1, q.y1, q.u1, q.v1, q.colour, q.mu, q.mv));
  test::pushVertex(data, vertex(q.x0, q.y1, q.u0, q.v1, q.colour, q.mu, q.mv));
  const auto first = static_cast<uint32_t>(data.indices.size());
  for (uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) data.indices.push_back(base + i);
  if (data.batches.empty()) data.batches.push_back(batch(first, 0));
  data.batches.back().indexCount += 6;
}

const Affine kIdentity{};   // world = pixels (y down)

// One blend of premultiplied `src` over `dst`, rounded as the rasteriser does.
Rgba over(Rgba src, Rgba dst) {
  Rgba out{};
  const double sa = src[3] / 255.0;
  for (size_t k = 0; k < 4; ++k) {
    out[k] = static_cast<uint8_t>(std::lround(std::floor((src[k] / 255.0 + dst[k] / 255.0 * (1 - sa)) * 255.0 + 0.5)));
  }
  return out;
}

TEST(RenderRasterFill, OpaqueQuadCoversExactPixels) {
  const RasterImage white = solidImage(1, 1, {255, 255, 255, 255});
  SoftwareRasterizer r;
  r.setTexture(0, &white);
  DrawData data;
  addQuad(data, {2, 1, 6, 5});
  RasterImage target = solidImage(8, 8, {0, 0, 0, 0});
  r.draw(data, kIdentity, target);
  for (int32_t y = 0; y < 8; ++y) {
    for (int32_t x = 0; x < 8; ++x) {
      const bool in = x >= 2 && x < 6 && y >= 1 && y < 5;
      EXPECT_EQ(pixel(target, x, y)[3], in ? 255 : 0) << x << "," << y;
    }
  }
}

TEST(RenderRasterFill, EdgesThroughPixelCentresFollowTheTopLeftRule) {
  // Edges at x = 1.5 and 4.5, y = 2.5 and 6.5 pass through pixel centres: the left and top ones
  // include them, the right and bottom ones do not.
  const RasterImage white = solidImage(1, 1, {255, 255, 255, 255});
  SoftwareRasterizer r;
  r.setTexture(0, &white);
  DrawData data;
  addQuad(data, {1.5f, 2.5f, 4.5f, 6.5f});
  RasterImage target = solidImage(8, 8, {0, 0, 0, 0});
  r.draw(data, kIdentity, target);
  for (int32_t y = 0; y < 8; ++y) {
    for (int32_t x = 0; x < 8; ++x) {
      const bool in = x >= 1 && x < 4 && y >= 2 && y < 6;
      EXPECT_EQ(pixel(target, x, y)[3], in ? 255 : 0) << x << "," << y;
    }
  }
}

// A fan of triangles round a pixel centre, rim on pixel centres, drawn half-transparent over an
// opaque background: every pixel is blended once or not at all.
void expectFanDrawnOnce(const Affine& toPixel, bool flipWinding) {
  const RasterImage white = solidImage(1, 1, {255, 255, 255, 255});
  SoftwareRasterizer r;
  r.setTexture(0, &white);
  DrawData data;
  const Rgba half{64, 64, 64, 128};
  // Rim of the square [0.5, 16.5]², 16 points, centre (8.5, 8.5), in pixel coordinates.
  std::vector<std::array<double, 2>> rim;
  for (int i = 0; i < 4; ++i) rim.push_back({0.5 + 4 * i, 0.5});
  for (int i = 0; i < 4; ++i) rim.push_back({16.5, 0.5 + 4 * i});
  for (int i = 0; i < 4; ++i) rim.push_back({16.5 - 4 * i, 16.5});
  for (int i = 0; i < 4; ++i) rim.push_back({0.5, 16.5 - 4 * i});
  const Affine inv = [&] {   // pixel → world for the given transform (axis-aligned)
    Affine m;
    m.a = 1 / toPixel.a;
    m.d = 1 / toPixel.d;
    m.tx = -toPixel.tx / toPixel.a;
    m.ty = -toPixel.ty / toPixel.d;
    return m;
  }();
  auto world = [&](double px, double py, Rgba c) {
    return vertex(static_cast<float>(inv.a * px + inv.tx), static_cast<float>(inv.d * py + inv.ty), 0.5f, 0.5f, c);
  };
  test::pushVertex(data, world(8.5, 8.5, half));
  for (const auto& p : rim) test::pushVertex(data, world(p[0], p[1], half));
  for (uint32_t i = 0; i < rim.size(); ++i) {
    const uint32_t a = 1 + i, b = 1 + (i + 1) % static_cast<uint32_t>(rim.size());
    data.indices.push_back(0);
    data.indices.push_back(flipWinding ? b : a);
    data.indices.push_back(flipWinding ? a : b);
  }
  data.batches.push_back(batch(0, static_cast<uint32_t>(data.indices.size())));
  const Rgba bg{200, 100, 50, 255};
  RasterImage target = solidImage(20, 20, bg);
  r.draw(data, toPixel, target);
  const Rgba once = over(half, bg);
  int blended = 0;
  for (int32_t y = 0; y < 20; ++y) {
    for (int32_t x = 0; x < 20; ++x) {
      const Rgba p = pixel(target, x, y);
      const bool in = x >= 0 && x < 16 && y >= 0 && y < 16;   // centres in [0.5, 16.5)
      EXPECT_EQ(p, in ? once : bg) << x << "," << y;
      blended += p == once;
    }
  }
  EXPECT_EQ(blended, 16 * 16);
}

TEST(RenderRasterFill, SharedEdgesDrawEachPixelOnce) {
  expectFanDrawnOnce(kIdentity, false);
  expectFanDrawnOnce(kIdentity, true);
}

TEST(RenderRasterFill, SharedEdgesDrawEachPixelOnceThroughAFlippingView) {
  // World y up (the view transform flips it): world CCW triangles are CW in pixels.
  expectFanDrawnOnce(viewTransform(-10, -10, 10, 10, 20, 20), false);
  expectFanDrawnOnce(viewTransform(-10, -10, 10, 10, 20, 20), true);
}

TEST(RenderRasterFill, HalfTransparentQuadSplitAlongADiagonalIsBlendedOnce) {
  // The diagonal of an 8×8 quad at integer corners runs through pixel centres.
  const RasterImage white = solidImage(1, 1, {255, 255, 255, 255});
  SoftwareRasterizer r;
  r.setTexture(0, &white);
  DrawData data;
  const Rgba half{0, 0, 128, 128};
  addQuad(data, {0, 0, 8, 8, 0, 0, 1, 1, half});
  addQuad(data, {8, 0, 10, 8, 0, 0, 1, 1, half});   // shares the edge x = 8
  const Rgba bg{255, 255, 255, 255};
  RasterImage target = solidImage(12, 10, bg);
  r.draw(data, kIdentity, target);
  const Rgba once = over(half, bg);
  for (int32_t y = 0; y < 10; ++y) {
    for (int32_t x = 0; x < 12; ++x) EXPECT_EQ(pixel(target, x, y), (x < 10 && y < 8) ? once : bg) << x << "," << y;
  }
}

TEST(RenderRasterFill, DegenerateAndOutOfRangeTrianglesDrawNothing) {
  const RasterImage white = solidImage(1, 1, {255, 255, 255, 255});
  SoftwareRasterizer r;
  r.setTexture(0, &white);
  DrawData data;
  test::setVertices(data, {vertex(0, 0, 0, 0), vertex(4, 4, 0, 0), vertex(8, 8, 0, 0), vertex(NAN, 1, 0, 0)});
  data.indices = {0, 1, 2, 0, 1, 3, 0, 1, 99, 0};   // collinear, NaN, bad index, incomplete
  data.batches.push_back(batch(0, 10));
  data.batches.push_back(batch(8, 100));   // past the end
  RasterImage target = solidImage(8, 8, {0, 0, 0, 0});
  r.draw(data, kIdentity, target);
  for (uint8_t b : target.rgba) ASSERT_EQ(b, 0);
}

TEST(RenderRasterFill, MissingTextureDrawsNothingAndEmptyTargetIsSized) {
  SoftwareRasterizer r;
  DrawData data;
  addQuad(data, {0, 0, 4, 4});
  RasterImage target{4, 4, {}};
  r.draw(data, kIdentity, target);
  ASSERT_EQ(target.rgba.size(), 4u * 4 * 4);
  for (uint8_t b : target.rgba) ASSERT_EQ(b, 0);
  const RasterImage white = solidImage(1, 1, {255, 255, 255, 255});
  r.setTexture(0, &white);
  r.setTexture(0, nullptr);
  r.draw(data, kIdentity, target);
  for (uint8_t b : target.rgba) ASSERT_EQ(b, 0);
}

// 2×2 texture: left column 0, right column 200 (red); top row green 40, bottom row green 120.
RasterImage twoByTwo() {
  RasterImage t = solidImage(2, 2, {0, 0, 0, 255});
  setPixel(t, 0, 0, {0, 40, 0, 255});
  setPixel(t, 1, 0, {200, 40, 0, 255});
  setPixel(t, 0, 1, {0, 120, 0, 255});
  setPixel(t, 1, 1, {200, 120, 0, 255});
  return t;
}

TEST(RenderRasterSample, BilinearAtKnownUvs) {
  const RasterImage tex = twoByTwo();
  SoftwareRasterizer r;
  r.setTexture(0, &tex);
  struct Case {
    float u, v;
    Rgba expected;
  };
  const Case cases[] = {
      {0.25f, 0.25f, {0, 40, 0, 255}},       // texel centre (0, 0)
      {0.75f, 0.75f, {200, 120, 0, 255}},    // texel centre (1, 1)
      {0.5f, 0.5f, {100, 80, 0, 255}},       // the middle: all four equally
      {0.375f, 0.25f, {50, 40, 0, 255}},     // a quarter of the way from (0, 0) to (1, 0)
      {0.25f, 0.625f, {0, 100, 0, 255}},     // three quarters from (0, 0) to (0, 1)
      {0.625f, 0.375f, {150, 60, 0, 255}},   // (0.75, 0.25) of the way
  };
  for (const Case& c : cases) {
    DrawData data;
    addQuad(data, {1, 1, 2, 2, c.u, c.v, c.u, c.v});   // constant UV over one pixel
    RasterImage target = solidImage(3, 3, {0, 0, 0, 0});
    r.draw(data, kIdentity, target);
    EXPECT_EQ(pixel(target, 1, 1), c.expected) << c.u << "," << c.v;
  }
}

TEST(RenderRasterSample, InterpolatesUvAcrossTheTriangle) {
  // UV 0…1 over 4 pixels of a 2×2 texture: pixel centres at u = 1/8, 3/8, 5/8, 7/8, i.e. texel
  // coordinates −0.25 (clamped), 0.25, 0.75, 1.25 (clamped).
  const RasterImage tex = twoByTwo();
  SoftwareRasterizer r;
  r.setTexture(0, &tex);
  DrawData data;
  addQuad(data, {0, 0, 4, 4});
  RasterImage target = solidImage(4, 4, {0, 0, 0, 0});
  r.draw(data, kIdentity, target);
  const uint8_t red[4] = {0, 50, 150, 200};
  const uint8_t green[4] = {40, 60, 100, 120};
  for (int32_t y = 0; y < 4; ++y) {
    for (int32_t x = 0; x < 4; ++x) {
      EXPECT_EQ(pixel(target, x, y), (Rgba{red[x], green[y], 0, 255})) << x << "," << y;
    }
  }
}

TEST(RenderRasterSample, ClampsToEdge) {
  const RasterImage tex = twoByTwo();
  SoftwareRasterizer r;
  r.setTexture(0, &tex);
  struct Case {
    float u, v;
    Rgba expected;
  };
  const Case cases[] = {
      {-3.0f, -5.0f, {0, 40, 0, 255}},    {7.0f, -0.1f, {200, 40, 0, 255}}, {-0.2f, 9.0f, {0, 120, 0, 255}},
      {1.0f, 1.0f, {200, 120, 0, 255}},   {0.0f, 0.0f, {0, 40, 0, 255}},    {0.5f, 1.5f, {100, 120, 0, 255}},
      {1e30f, -1e30f, {200, 40, 0, 255}},
  };
  for (const Case& c : cases) {
    DrawData data;
    addQuad(data, {0, 0, 1, 1, c.u, c.v, c.u, c.v});
    RasterImage target = solidImage(1, 1, {0, 0, 0, 0});
    r.draw(data, kIdentity, target);
    EXPECT_EQ(pixel(target, 0, 0), c.expected) << c.u << "," << c.v;
  }
}

TEST(RenderRasterSample, VertexColourMultipliesTheTexture) {
  const RasterImage tex = solidImage(1, 1, {200, 100, 50, 255});
  SoftwareRasterizer r;
  r.setTexture(0, &tex);
  DrawData data;
  addQuad(data, {0, 0, 1, 1, 0, 0, 1, 1, {255, 128, 0, 255}});
  RasterImage target = solidImage(1, 1, {0, 0, 0, 0});
  r.draw(data, kIdentity, target);
  EXPECT_EQ(pixel(target, 0, 0), (Rgba{200, 50, 0, 255}));   // 100 · 128/255 = 50.2
}

TEST(RenderRasterBlend, OverlappingHalfTransparentQuadsFollowThePremultipliedFormula) {
  const RasterImage white = solidImage(1, 1, {255, 255, 255, 255});
  // A half-transparent premultiplied texel, to multiply texture and colour alpha too.
  const RasterImage halfTex = solidImage(1, 1, {128, 128, 128, 128});
  SoftwareRasterizer r;
  r.setTexture(0, &white);
  r.setTexture(1, &halfTex);
  const Rgba a{100, 0, 0, 128};   // premultiplied red at α 0.5
  const Rgba b{0, 60, 90, 153};   // premultiplied at α 0.6
  DrawData data;
  addQuad(data, {0, 0, 3, 3, 0, 0, 1, 1, a});
  addQuad(data, {1, 1, 4, 4, 0, 0, 1, 1, b});
  data.batches.back().indexCount = 6;
  data.batches.push_back(batch(6, 6, 1));
  for (const Rgba bg : {Rgba{0, 0, 0, 0}, Rgba{10, 20, 30, 255}, Rgba{40, 40, 0, 80}}) {
    RasterImage target = solidImage(5, 5, bg);
    r.draw(data, kIdentity, target);
    // b through the half texture (colour × texel, premultiplied, unrounded), over `dst`.
    auto bOver = [&](Rgba dst) {
      Rgba out{};
      const double sa = b[3] / 255.0 * (128 / 255.0);
      for (size_t k = 0; k < 4; ++k) {
        const double src = b[k] / 255.0 * (128 / 255.0);
        out[k] = static_cast<uint8_t>(std::floor((src + dst[k] / 255.0 * (1 - sa)) * 255.0 + 0.5));
      }
      return out;
    };
    const Rgba aOnly = over(a, bg);
    EXPECT_EQ(pixel(target, 0, 0), aOnly);
    EXPECT_EQ(pixel(target, 2, 0), aOnly);
    EXPECT_EQ(pixel(target, 4, 4), bg);
    // Where b overlaps a, it is blended over the stored (rounded) result of a.
    const Rgba bOnly = bOver(bg), both = bOver(aOnly);
    for (size_t k = 0; k < 4; ++k) EXPECT_EQ(pixel(target, 3, 3)[k], bOnly[k]) << "channel " << k;
    for (const auto& p : {std::array<int32_t, 2>{1, 1}, {2, 2}, {1, 2}, {2, 1}}) {
      const Rgba got = pixel(target, p[0], p[1]);
      for (size_t k = 0; k < 4; ++k) EXPECT_EQ(got[k], both[k]) << p[0] << "," << p[1] << " channel " << k;
    }
    EXPECT_EQ(pixel(target, 1, 1), pixel(target, 2, 2));
  }
}

// Matte tests: a 4×4 sheet whose left half is the content (opaque white) and whose right half is
// the matte sprite: column 2 opaque, column 3 transparent, except texel (2, 3) at half alpha.
struct MatteScene {
  RasterImage sheet = solidImage(4, 4, {0, 0, 0, 0});
  MatteScene() {
    for (int32_t y = 0; y < 4; ++y) {
      setPixel(sheet, 0, y, {255, 255, 255, 255});
      setPixel(sheet, 1, y, {255, 255, 255, 255});
      setPixel(sheet, 2, y, {255, 255, 255, 255});
    }
    setPixel(sheet, 2, 3, {128, 128, 128, 128});
  }
  static constexpr std::array<float, 4> kMatteRect{0.5f, 0.0f, 1.0f, 1.0f};

  // The pixel drawn with content UV inside the content, matte UV (mu, mv), over black.
  Rgba draw(MaskMode mode, float mu, float mv, bool withMatteTexture = true) const {
    SoftwareRasterizer r;
    r.setTexture(0, &sheet);
    DrawData data;
    addQuad(data, {0, 0, 1, 1, 0.25f, 0.5f, 0.25f, 0.5f, {255, 255, 255, 255}, mu, mv});
    data.batches.back().mask = mode;
    data.batches.back().matteSheet = withMatteTexture ? 0 : 7;
    for (size_t k = 0; k < 4; ++k) data.batches.back().matteRect[k] = kMatteRect[k];
    RasterImage target = solidImage(1, 1, {0, 0, 0, 255});
    r.draw(data, kIdentity, target);
    return pixel(target, 0, 0);
  }
};

constexpr Rgba kShown{255, 255, 255, 255};
constexpr Rgba kHidden{0, 0, 0, 255};

TEST(RenderRasterMatte, CutterHidesInsideTheMatteAndInverseKeeps) {
  const MatteScene s;
  const float opaqueU = 2.5f / 4, clearU = 3.5f / 4, v = 1.5f / 4;
  EXPECT_EQ(s.draw(MaskMode::None, opaqueU, v), kShown);
  EXPECT_EQ(s.draw(MaskMode::Cutter, opaqueU, v), kHidden);
  EXPECT_EQ(s.draw(MaskMode::InverseCutter, opaqueU, v), kShown);
  EXPECT_EQ(s.draw(MaskMode::None, clearU, v), kShown);
  EXPECT_EQ(s.draw(MaskMode::Cutter, clearU, v), kShown);
  EXPECT_EQ(s.draw(MaskMode::InverseCutter, clearU, v), kHidden);
}

TEST(RenderRasterMatte, OutsideTheRectTheBorderTexelDecides) {
  const MatteScene s;
  const float v = 1.5f / 4;
  // Left of the rect (u < 0.5, over the content's opaque texels): clamped to column 2, opaque —
  // not to the content texels next to it, and not blended with them.
  for (const float u : {0.49f, 0.3f, 0.0f, -5.0f}) {
    EXPECT_EQ(s.draw(MaskMode::Cutter, u, v), kHidden) << u;
    EXPECT_EQ(s.draw(MaskMode::InverseCutter, u, v), kShown) << u;
  }
  // Right of it (u > 1): clamped to column 3, transparent.
  for (const float u : {1.01f, 3.0f}) {
    EXPECT_EQ(s.draw(MaskMode::Cutter, u, v), kShown) << u;
    EXPECT_EQ(s.draw(MaskMode::InverseCutter, u, v), kHidden) << u;
  }
  // The rect's left edge itself (u = 0.5) is clamped to column 2's centre: fully opaque, where an
  // unclamped bilinear sample would be half content, half matte.
  EXPECT_EQ(s.draw(MaskMode::Cutter, 0.5f, v), kHidden);
  // Below the rect, column 2: clamped to row 3, the half-alpha texel.
  const Rgba cut = s.draw(MaskMode::Cutter, 2.5f / 4, 2.0f);
  const Rgba inv = s.draw(MaskMode::InverseCutter, 2.5f / 4, 2.0f);
  EXPECT_EQ(cut, (Rgba{127, 127, 127, 255}));   // white × (1 − 128/255) over black
  EXPECT_EQ(inv, (Rgba{128, 128, 128, 255}));   // white × 128/255
}

TEST(RenderRasterMatte, MatteAlphaIsInterpolatedBilinearlyInsideTheRect) {
  const MatteScene s;
  // Halfway between columns 2 (α 1) and 3 (α 0): α 0.5.
  const Rgba cut = s.draw(MaskMode::Cutter, 0.75f, 1.5f / 4);
  EXPECT_EQ(cut, (Rgba{128, 128, 128, 255}));
}

TEST(RenderRasterMatte, MissingMatteTextureMasksNothing) {
  const MatteScene s;
  EXPECT_EQ(s.draw(MaskMode::Cutter, 2.5f / 4, 0.4f, false), kShown);
  EXPECT_EQ(s.draw(MaskMode::InverseCutter, 2.5f / 4, 0.4f, false), kHidden);
}

// A random scene: textured, coloured, masked triangles in a flipping view.
DrawData randomScene(uint32_t seed, int triangles) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> pos(-60, 60), uv(-0.2f, 1.2f);
  std::uniform_int_distribution<int> byte(0, 255), mode(0, 2);
  DrawData data;
  for (int t = 0; t < triangles; ++t) {
    if (t % 8 == 0) {
      data.batches.push_back(batch(static_cast<uint32_t>(data.indices.size()), 0, static_cast<Index>(t / 8 % 2),
                                   static_cast<MaskMode>(mode(rng)), {0.1f, 0.2f, 0.6f, 0.9f}));
    }
    for (int k = 0; k < 3; ++k) {
      const auto a = static_cast<uint8_t>(byte(rng));
      const auto premul = [&] { return static_cast<uint8_t>(byte(rng) * a / 255); };
      data.indices.push_back(static_cast<uint32_t>(data.positions.size()));
      test::pushVertex(data, vertex(pos(rng), pos(rng), uv(rng), uv(rng), {premul(), premul(), premul(), a}, uv(rng), uv(rng)));
    }
    data.batches.back().indexCount += 3;
  }
  return data;
}

RasterImage randomTexture(uint32_t seed, int32_t w, int32_t h) {
  std::mt19937 rng(seed);
  RasterImage t = solidImage(w, h, {0, 0, 0, 0});
  for (size_t i = 0; i < t.rgba.size(); i += 4) {
    const auto a = static_cast<uint8_t>(rng() & 0xFF);
    for (size_t k = 0; k < 3; ++k) t.rgba[i + k] = static_cast<uint8_t>((rng() & 0xFF) * a / 255);
    t.rgba[i + 3] = a;
  }
  return t;
}

TEST(RenderRasterDeterminism, SameInputSameBytes) {
  const RasterImage t0 = randomTexture(1, 37, 23), t1 = randomTexture(2, 16, 64);
  const DrawData data = randomScene(7, 400);
  const Affine view = viewTransform(-50, -40, 50, 40, 97, 83);
  auto render = [&] {
    SoftwareRasterizer r;
    r.setTexture(0, &t0);
    r.setTexture(1, &t1);
    RasterImage target = solidImage(97, 83, {5, 10, 15, 255});
    r.draw(data, view, target);
    return target.rgba;
  };
  const std::vector<uint8_t> first = render();
  EXPECT_EQ(first, render());
  // Something was drawn.
  EXPECT_NE(first, solidImage(97, 83, {5, 10, 15, 255}).rgba);
  // The same rasteriser drawing twice into fresh targets agrees too.
  SoftwareRasterizer r;
  r.setTexture(0, &t0);
  r.setTexture(1, &t1);
  RasterImage a = solidImage(97, 83, {5, 10, 15, 255}), b = a;
  r.draw(data, view, a);
  r.draw(data, view, b);
  EXPECT_EQ(a.rgba, b.rgba);
  EXPECT_EQ(a.rgba, first);
}

TEST(RenderRasterClip, HugeTrianglesAreClippedWithoutGapsOrOverlaps) {
  const RasterImage white = solidImage(1, 1, {255, 255, 255, 255});
  SoftwareRasterizer r;
  r.setTexture(0, &white);
  const Rgba half{0, 64, 0, 128};
  const Rgba bg{0, 0, 0, 255};
  const Rgba once = over(half, bg);
  {
    DrawData data;
    addQuad(data, {-1e7f, -1e7f, 1e7f, 1e7f, 0, 0, 1, 1, half});
    RasterImage target = solidImage(16, 16, bg);
    r.draw(data, kIdentity, target);
    for (int32_t y = 0; y < 16; ++y) {
      for (int32_t x = 0; x < 16; ++x) ASSERT_EQ(pixel(target, x, y), once) << x << "," << y;
    }
  }
  {
    // One edge on screen at x = 3, the rest far away: columns 3… covered.
    DrawData data;
    addQuad(data, {3, -1e9f, 1e9f, 1e9f, 0, 0, 1, 1, half});
    RasterImage target = solidImage(16, 16, bg);
    r.draw(data, kIdentity, target);
    for (int32_t y = 0; y < 16; ++y) {
      for (int32_t x = 0; x < 16; ++x) ASSERT_EQ(pixel(target, x, y), x >= 3 ? once : bg) << x << "," << y;
    }
  }
  {
    // A steep shared edge from (8, −1e6) to (8.25, 1e6) with both triangles of a fan reaching far out.
    DrawData data;
    test::setVertices(data, {vertex(8, -1e6f, 0, 0, half), vertex(8.25f, 1e6f, 0, 0, half), vertex(-1e6f, 0, 0, 0, half),
                     vertex(1e6f, 0, 0, 0, half)});
    data.indices = {0, 1, 2, 0, 3, 1};
    data.batches.push_back(batch(0, 6));
    RasterImage target = solidImage(16, 16, bg);
    r.draw(data, kIdentity, target);
    for (int32_t y = 0; y < 16; ++y) {
      for (int32_t x = 0; x < 16; ++x) ASSERT_EQ(pixel(target, x, y), once) << x << "," << y;
    }
  }
}

TEST(RenderRasterClip, ClippedUvsMatchTheUnclippedPlane) {
  // A quad far larger than the target with UVs spanning it: the visible part samples the same
  // texels as the plane equation predicts (within rounding).
  RasterImage tex = solidImage(256, 1, {0, 0, 0, 255});
  for (int32_t x = 0; x < 256; ++x) setPixel(tex, x, 0, {static_cast<uint8_t>(x), 0, 0, 255});
  SoftwareRasterizer r;
  r.setTexture(0, &tex);
  DrawData data;
  // x from −4000 to 4000 maps u from 0 to 1: texel coordinate 256·(x + 4000)/8000 − 0.5.
  addQuad(data, {-4000, -4000, 4000, 4000});
  RasterImage target = solidImage(16, 4, {0, 0, 0, 0});
  r.draw(data, kIdentity, target);
  for (int32_t x = 0; x < 16; ++x) {
    const double t = 256.0 * (x + 0.5 + 4000) / 8000 - 0.5;
    EXPECT_NEAR(pixel(target, x, 1)[0], t, 1.0) << x;
  }
}

TEST(RenderRasterView, MapsTheWorldRectangleOntoTheImage) {
  const Affine m = viewTransform(-100, -50, 300, 150, 800, 300);
  auto map = [&](double x, double y) {
    return std::array<double, 2>{m.a * x + m.c * y + m.tx, m.b * x + m.d * y + m.ty};
  };
  auto expectNear = [](std::array<double, 2> got, double x, double y) {
    EXPECT_NEAR(got[0], x, 1e-9);
    EXPECT_NEAR(got[1], y, 1e-9);
  };
  expectNear(map(-100, 150), 0, 0);     // top-left
  expectNear(map(300, -50), 800, 300);  // bottom-right
  expectNear(map(300, 150), 800, 0);
  expectNear(map(-100, -50), 0, 300);
  expectNear(map(100, 50), 400, 150);   // centre
  EXPECT_DOUBLE_EQ(m.a, 2.0);           // non-uniform: 800/400 and 300/200
  EXPECT_DOUBLE_EQ(m.d, -1.5);
  EXPECT_EQ(m.b, 0.0);
  EXPECT_EQ(m.c, 0.0);
  const Affine flat = viewTransform(5, 5, 5, 5, 10, 20);   // no extent: the centre lines
  EXPECT_TRUE(std::isfinite(flat.a) && std::isfinite(flat.d) && std::isfinite(flat.tx) && std::isfinite(flat.ty));
  EXPECT_DOUBLE_EQ(flat.tx, 5.0);
  EXPECT_DOUBLE_EQ(flat.ty, 10.0);
}

TEST(RenderRasterPerf, FullFrame1024) {
  // Two triangles covering a 1024² frame with a 1024² texture.
  const RasterImage tex = randomTexture(3, 1024, 1024);
  SoftwareRasterizer r;
  r.setTexture(0, &tex);
  DrawData data;
  addQuad(data, {-1, -1, 1, 1, 0, 0, 1, 1, {255, 255, 255, 255}});
  const Affine view = viewTransform(-1, -1, 1, 1, 1024, 1024);
  RasterImage target = solidImage(1024, 1024, {0, 0, 0, 255});
  r.draw(data, view, target);   // warm up
  const int runs = 5;
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < runs; ++i) r.draw(data, view, target);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() / runs;
  std::cout << "[ RenderRasterPerf ] full 1024x1024 frame: " << ms << " ms\n";
  RecordProperty("ms_per_frame", std::to_string(ms));
  EXPECT_LT(ms, 5000.0);   // generous: sanitizer and debug builds run here too
}

}  // namespace
}  // namespace hrt
