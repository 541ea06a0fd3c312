// Quads and meshes appended to draw data (mesh_append.hpp).
#include "render/mesh_append.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>

#include "model/affine.hpp"
#include "render/sprite_uv.hpp"

namespace hrt::render {

namespace {

uint8_t toByte(double v) {
  if (!(v > 0)) return 0;
  if (v >= 1) return 255;
  return static_cast<uint8_t>(std::lround(v * 255.0));
}

// The shared part of quads and meshes: a cols × rows grid, row-major from the sprite's top-left.
// `world` are the (skinned) positions drawn, `rest` the positions before skinning (matte UVs,
// winding). `flip`: the grid is mirrored in world space, so the triangles are wound the other way.
void appendGrid(const Project& project, Index sheet, Index sprite, MeshGrid grid, std::span<const Vec2> world,
                std::span<const Vec2> rest, bool flip, float opacity, const Color& tint, const MaskSpec& mask,
                const DrawOrigin& origin, DrawData& out) {
  const Sprite& s = project.sprites[sprite];
  const Index texture = project.textureOf(sheet, sprite);   // the sheet, or its page holding the sprite
  const MatteMap matte = matteMap(project, sheet, mask);
  if (matte.hidden) return;

  const auto cols = static_cast<uint32_t>(grid.cols), rows = static_cast<uint32_t>(grid.rows);
  const VertexColor color = vertexColor(tint, opacity);
  const DrawKey key{origin.node, origin.poseIndex, origin.prop, texture, sprite, matte.sheet,
                    matte.mode == MaskMode::None ? kNoIndex : mask.matteSprite, packedColor(color),
                    cols, rows, flip, static_cast<uint8_t>(matte.mode), 0, 0, 0, 0};
  DrawWriter w(out, project, key, matte.rect, 6 * (cols - 1) * (rows - 1), origin);
  const size_t count = size_t{cols} * rows;
  VertexPosition* p = w.positions();
  for (size_t i = 0; i < count; ++i) p[i] = {static_cast<float>(world[i].x), static_cast<float>(world[i].y)};
  if (matte.mode != MaskMode::None) {
    MatteCoord* m = w.matteCoords();
    for (size_t i = 0; i < count; ++i) matte.uv(rest[i], m[i].mu, m[i].mv);
  }
  if (!w.rewrite()) {
    w.finish();
    return;
  }

  double sheetW, sheetH;
  sheetSize(project.sheets[texture], sheetW, sheetH);
  const UvRect uv = uvRect(s, sheetW, sheetH);
  VertexUv* vx = w.uvs();
  for (uint32_t r = 0; r < rows; ++r) {
    const float v = gridV(uv, r, rows);
    for (uint32_t c = 0; c < cols; ++c, ++vx) *vx = {gridU(uv, c, cols), v};
  }
  const uint32_t base = w.base();
  uint32_t* idx = w.indices();
  for (uint32_t r = 0; r + 1 < rows; ++r) {
    for (uint32_t c = 0; c + 1 < cols; ++c, idx += 6) {
      const uint32_t tl = base + r * cols + c, tr = tl + 1, bl = tl + cols, br = bl + 1;
      // In sprite space (y up, rows going down) TL → BL → BR and TL → BR → TR are counter-clockwise.
      idx[0] = tl;
      idx[1] = flip ? br : bl;
      idx[2] = flip ? bl : br;
      idx[3] = tl;
      idx[4] = flip ? tr : br;
      idx[5] = flip ? br : tr;
    }
  }
  w.finish();
}

// Appends `count` indices to the last batch when it has the same texture and mask, else starts one.
void addIndices(DrawData& out, Index sheet, MaskMode mode, Index matteSheet, const float rect[4], uint32_t first,
                uint32_t count) {
  if (!out.batches.empty()) {
    RenderBatch& last = out.batches.back();
    if (last.sheet == sheet && last.mask == mode && last.matteSheet == matteSheet &&
        last.matteRect[0] == rect[0] && last.matteRect[1] == rect[1] && last.matteRect[2] == rect[2] &&
        last.matteRect[3] == rect[3] && last.firstIndex + last.indexCount == first) {
      last.indexCount += count;
      return;
    }
  }
  out.batches.push_back(RenderBatch{sheet, first, count, mode, matteSheet, {rect[0], rect[1], rect[2], rect[3]}});
}

// Everything but the colour: draws that differ only there keep their UVs, indices and batch.
bool sameLayout(const DrawKey& a, const DrawKey& b) {
  return a.node == b.node && a.poseIndex == b.poseIndex && a.prop == b.prop && a.texture == b.texture &&
         a.sprite == b.sprite && a.matteTexture == b.matteTexture && a.matteSprite == b.matteSprite &&
         a.cols == b.cols && a.rows == b.rows && a.flip == b.flip && a.mask == b.mask && a.mesh == b.mesh;
}

}  // namespace

// One counter for the process: two DrawData never hold the same version for different streams, so a
// renderer drawing several of them can tell them apart by it.
uint64_t newDrawVersion() {
  static std::atomic<uint64_t> last{0};
  return last.fetch_add(1, std::memory_order_relaxed) + 1;
}

void diverge(DrawData& out) {
  DrawData::Cursor& c = out.cursor;
  c.matching = false;
  out.staticVersion = newDrawVersion();
  out.colorVersion = newDrawVersion();
  c.colorsChanged = true;
  out.uvs.resize(c.vertices);
  out.colors.resize(c.vertices);
  out.indices.resize(c.indices);
  out.batches.resize(c.batches);
  // The last batch kept may have gone on into the previous frame's next draws.
  if (!out.batches.empty()) {
    RenderBatch& last = out.batches.back();
    last.indexCount = static_cast<uint32_t>(c.indices) - last.firstIndex;
  }
  out.items.resize(c.items);
  out.keys.resize(c.keys);
}

DrawWriter::DrawWriter(DrawData& out, const Project& project, const DrawKey& key, const float matteRect[4],
                       uint32_t indexCount, const DrawOrigin& origin)
    : out_(out), key_(key), rect_{matteRect[0], matteRect[1], matteRect[2], matteRect[3]},
      base_(static_cast<uint32_t>(out.cursor.vertices)), vertexCount_(uint32_t{key.cols} * key.rows),
      indexCount_(indexCount), recordItem_(origin.recordItem) {
  DrawData::Cursor& c = out.cursor;
  if (!c.inFrame) {   // appending after clear() or a finished frame: the static part changes
    c.matching = false;
    out.staticVersion = newDrawVersion();
    out.colorVersion = newDrawVersion();
  }
  rewrite_ = !(c.matching && out.keyedProject == &project && c.keys < out.keys.size() &&
               sameLayout(out.keys[c.keys], key));
  if (rewrite_ && c.matching) diverge(out);
  out.keyedProject = &project;
  const size_t end = c.vertices + vertexCount_;
  // Every vertex of a draw has its colour, written whenever it differs from what is there.
  if (rewrite_) {
    out.colors.resize(end);
  } else if (out.keys[c.keys].rgba != key.rgba) {
    recolor_ = true;
    out.keys[c.keys].rgba = key.rgba;
    if (!c.colorsChanged) {
      out.colorVersion = newDrawVersion();
      c.colorsChanged = true;
    }
  }
  if (rewrite_ || recolor_) {
    VertexColor color;
    std::memcpy(&color, &key.rgba, sizeof color);
    std::fill(out.colors.data() + base_, out.colors.data() + end, color);
  }
  if (out.positions.size() < end) out.positions.resize(end);
  if (out.matteCoords.size() < end) out.matteCoords.resize(end);
  // An unmasked draw's matte coordinates are 0; the previous frame's here may not have been.
  if (rewrite_ && key.mask == static_cast<uint8_t>(MaskMode::None)) {
    std::fill(out.matteCoords.data() + base_, out.matteCoords.data() + end, MatteCoord{0, 0});
  }
}

VertexUv* DrawWriter::uvs() {
  out_.uvs.resize(base_ + size_t{vertexCount_});
  return out_.uvs.data() + base_;
}

uint32_t* DrawWriter::indices() {
  const size_t first = out_.cursor.indices;
  out_.indices.resize(first + indexCount_);
  return out_.indices.data() + first;
}

void DrawWriter::finish() {
  DrawData::Cursor& c = out_.cursor;
  const auto firstIndex = static_cast<uint32_t>(c.indices);
  if (key_.mask != static_cast<uint8_t>(MaskMode::None)) {
    VertexRange& m = out_.maskedVertices;
    if (m.empty()) m.first = base_;
    m.end = base_ + vertexCount_;
  }
  c.vertices += vertexCount_;
  if (!rewrite_) {
    const DrawKey& old = out_.keys[c.keys++];
    c.indices = old.indexEnd;
    c.batches = old.batchEnd;
    c.items = old.itemEnd;
    return;
  }
  c.indices += indexCount_;
  addIndices(out_, key_.texture, static_cast<MaskMode>(key_.mask), key_.matteTexture, rect_, firstIndex, indexCount_);
  if (recordItem_) out_.items.push_back({key_.poseIndex, key_.node, firstIndex, indexCount_, key_.prop});
  c.batches = out_.batches.size();
  c.items = out_.items.size();
  key_.indexEnd = static_cast<uint32_t>(c.indices);
  key_.batchEnd = static_cast<uint32_t>(c.batches);
  key_.itemEnd = static_cast<uint32_t>(c.items);
  out_.keys.push_back(key_);
  ++c.keys;
}

// Mask (§11): a cutter without a matte drawing cuts nothing; an inverse cutter without one hides
// everything.
MatteMap matteMap(const Project& project, Index sheet, const MaskSpec& mask) {
  MatteMap m;
  const bool hasMatte = mask.matteSprite != kNoIndex && mask.matteSprite < project.sprites.size();
  if (mask.mode == MaskMode::None || !hasMatte) {
    m.hidden = mask.mode == MaskMode::InverseCutter;
    return m;
  }
  m.mode = mask.mode;
  // The matte is in the drawing's sheet (§11), though a split sheet may hold it on another page.
  m.sheet = project.textureOf(sheet, mask.matteSprite);
  sheetSize(project.sheets[m.sheet], m.w, m.h);
  const UvRect r = uvRect(project.sprites[mask.matteSprite], m.w, m.h);
  m.rect[0] = static_cast<float>(r.u0);
  m.rect[1] = static_cast<float>(r.v0);
  m.rect[2] = static_cast<float>(r.u1);
  m.rect[3] = static_cast<float>(r.v1);
  m.toMatte = model::inverse(mask.matteMatrix);
  m.uc = (r.u0 + r.u1) * 0.5;
  m.vc = (r.v0 + r.v1) * 0.5;
  return m;
}

void MatteMap::uv(Vec2 rest, float& mu, float& mv) const {
  double mx, my;
  model::apply(toMatte, rest.x, rest.y, mx, my);
  mu = static_cast<float>(uc + mx / w);
  mv = static_cast<float>(vc - my / h);
}

// Straight tint × opacity, premultiplied, rounded to the nearest byte (reference §12).
VertexColor vertexColor(const Color& tint, float opacity) {
  const double a = std::clamp(static_cast<double>(tint.a), 0.0, 1.0) * std::clamp(static_cast<double>(opacity), 0.0, 1.0);
  return {toByte(tint.r * a), toByte(tint.g * a), toByte(tint.b * a), toByte(a)};
}

bool validSprite(const Project& project, Index sheet, Index sprite) {
  return sheet < project.sheets.size() && sprite < project.sprites.size();
}

uint32_t packedColor(VertexColor color) {
  uint32_t rgba;
  std::memcpy(&rgba, &color, sizeof rgba);
  return rgba;
}

bool fitsIndices(const DrawData& out, size_t vertexCount, size_t indexCount) {
  constexpr size_t kMax = std::numeric_limits<uint32_t>::max();
  return vertexCount <= kMax - out.cursor.vertices && indexCount <= kMax - out.cursor.indices;
}

void appendQuad(const Project& project, Index sheet, Index sprite, const Affine& matrix, float opacity,
                const Color& tint, const MaskSpec& mask, const DrawOrigin& origin, DrawData& out) {
  if (!validSprite(project, sheet, sprite) || !fitsIndices(out, 4, 6)) return;
  const Sprite& s = project.sprites[sprite];
  const double hw = s.w * 0.5, hh = s.h * 0.5;   // the fx renderer's half-sizes (§8)
  Vec2 corners[4];
  model::apply(matrix, -hw, hh, corners[0].x, corners[0].y);    // top-left
  model::apply(matrix, hw, hh, corners[1].x, corners[1].y);     // top-right
  model::apply(matrix, -hw, -hh, corners[2].x, corners[2].y);   // bottom-left
  model::apply(matrix, hw, -hh, corners[3].x, corners[3].y);    // bottom-right
  const bool flip = matrix.a * matrix.d - matrix.b * matrix.c < 0;
  appendGrid(project, sheet, sprite, MeshGrid{2, 2}, corners, corners, flip, opacity, tint, mask, origin, out);
}

}  // namespace hrt::render

namespace hrt {

void DrawData::clear() {
  positions.clear();
  matteCoords.clear();
  maskedVertices = {};
  skinned.clear();
  boneMatrices.clear();
  influences.clear();
  colors.clear();
  uvs.clear();
  indices.clear();
  batches.clear();
  items.clear();
  keys.clear();
  cursor = {};
  staticVersion = render::newDrawVersion();
  colorVersion = render::newDrawVersion();
}

void DrawData::beginFrame() {
  cursor = {};
  cursor.matching = true;
  cursor.inFrame = true;
  maskedVertices = {};
  skinned.clear();
  boneMatrices.clear();
  influences.clear();
}

void DrawData::endFrame() {
  if (cursor.matching && cursor.keys != keys.size()) render::diverge(*this);   // fewer draws than before
  positions.resize(cursor.vertices);
  matteCoords.resize(cursor.vertices);
  cursor.matching = false;
  cursor.inFrame = false;
}

void appendSpriteQuad(const Project& project, Index sheet, Index sprite, const Affine& matrix, float opacity,
                      const Color& tint, const MaskSpec& mask, DrawData& out) {
  render::appendQuad(project, sheet, sprite, matrix, opacity, tint, mask, {}, out);
}

void appendSpriteMesh(const Project& project, Index sheet, Index sprite, MeshGrid grid,
                      std::span<const Vec2> skinnedVertices, std::span<const Vec2> unskinnedVertices,
                      float opacity, const Color& tint, const MaskSpec& mask, DrawData& out) {
  using namespace render;
  if (!validSprite(project, sheet, sprite) || grid.cols < 2 || grid.rows < 2) return;
  const size_t count = size_t(grid.cols) * size_t(grid.rows);
  if (skinnedVertices.size() < count || !fitsIndices(out, count, 6 * (size_t(grid.cols) - 1) * (size_t(grid.rows) - 1))) return;
  // Without rest positions the drawn ones stand in for them (an unskinned mesh).
  const std::span<const Vec2> rest = unskinnedVertices.size() >= count ? unskinnedVertices : skinnedVertices;
  // Orientation of the unskinned grid: in sprite space (TR − TL) × (BL − TL) is negative.
  const Vec2 tl = rest[0], tr = rest[size_t(grid.cols) - 1], bl = rest[count - size_t(grid.cols)];
  const bool flip = (tr.x - tl.x) * (bl.y - tl.y) - (tr.y - tl.y) * (bl.x - tl.x) > 0;
  appendGrid(project, sheet, sprite, grid, skinnedVertices, rest, flip, opacity, tint, mask, {}, out);
}

}  // namespace hrt
