// Quads and meshes appended to draw data (mesh_append.hpp).
#include "render/mesh_append.hpp"

#include <algorithm>
#include <cmath>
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
                Cursor& cur) {
  DrawData& out = cur.out;
  const Sprite& s = project.sprites[sprite];
  const Index texture = project.textureOf(sheet, sprite);   // the sheet, or its page holding the sprite
  double sheetW, sheetH;
  sheetSize(project.sheets[texture], sheetW, sheetH);
  const UvRect uv = uvRect(s, sheetW, sheetH);

  const MatteMap matte = matteMap(project, sheet, mask);
  if (matte.hidden) return;

  const Rgba8 color = vertexColor(tint, opacity);
  const auto cols = static_cast<uint32_t>(grid.cols), rows = static_cast<uint32_t>(grid.rows);
  const auto base = static_cast<uint32_t>(cur.nv);
  RenderVertex* vx = cur.vertices(size_t{cols} * rows);
  for (uint32_t r = 0; r < rows; ++r) {
    const float v = gridV(uv, r, rows);
    for (uint32_t c = 0; c < cols; ++c, ++vx) {
      const size_t i = size_t{r} * cols + c;
      vx->x = static_cast<float>(world[i].x);
      vx->y = static_cast<float>(world[i].y);
      vx->u = gridU(uv, c, cols);
      vx->v = v;
      vx->mu = 0;
      vx->mv = 0;
      if (matte.mode != MaskMode::None) matte.uv(rest[i], vx->mu, vx->mv);
      vx->r = color.r;
      vx->g = color.g;
      vx->b = color.b;
      vx->a = color.a;
    }
  }

  const auto first = static_cast<uint32_t>(cur.ni);
  const size_t indexCount = 6 * size_t{cols - 1} * (rows - 1);
  uint32_t* idx = cur.indices(indexCount);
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
  addIndices(out, texture, matte.mode, matte.sheet, matte.rect, first, static_cast<uint32_t>(indexCount));
}

}  // namespace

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
Rgba8 vertexColor(const Color& tint, float opacity) {
  const double a = std::clamp(static_cast<double>(tint.a), 0.0, 1.0) * std::clamp(static_cast<double>(opacity), 0.0, 1.0);
  return {toByte(tint.r * a), toByte(tint.g * a), toByte(tint.b * a), toByte(a)};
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

bool validSprite(const Project& project, Index sheet, Index sprite) {
  return sheet < project.sheets.size() && sprite < project.sprites.size();
}

bool fitsIndices(const Cursor& cur, size_t vertexCount) {
  return cur.nv + vertexCount <= std::numeric_limits<uint32_t>::max();
}

void recordItem(const DrawItem& d, uint32_t firstIndex, Cursor& cur) {
  const auto count = static_cast<uint32_t>(cur.ni) - firstIndex;
  if (count > 0) cur.out.items.push_back({d.poseIndex, d.node, firstIndex, count, kNoIndex});
}

void appendQuad(const Project& project, Index sheet, Index sprite, const Affine& matrix, float opacity,
                const Color& tint, const MaskSpec& mask, Cursor& cur) {
  if (!validSprite(project, sheet, sprite) || !fitsIndices(cur, 4)) return;
  const Sprite& s = project.sprites[sprite];
  const double hw = s.w * 0.5, hh = s.h * 0.5;   // the fx renderer's half-sizes (§8)
  Vec2 corners[4];
  model::apply(matrix, -hw, hh, corners[0].x, corners[0].y);    // top-left
  model::apply(matrix, hw, hh, corners[1].x, corners[1].y);     // top-right
  model::apply(matrix, -hw, -hh, corners[2].x, corners[2].y);   // bottom-left
  model::apply(matrix, hw, -hh, corners[3].x, corners[3].y);    // bottom-right
  const bool flip = matrix.a * matrix.d - matrix.b * matrix.c < 0;
  appendGrid(project, sheet, sprite, MeshGrid{2, 2}, corners, corners, flip, opacity, tint, mask, cur);
}

void appendMesh(const Project& project, Index sheet, Index sprite, MeshGrid grid, std::span<const Vec2> skinnedVertices,
                std::span<const Vec2> unskinnedVertices, float opacity, const Color& tint, const MaskSpec& mask,
                Cursor& cur) {
  if (!validSprite(project, sheet, sprite) || grid.cols < 2 || grid.rows < 2) return;
  const size_t count = size_t(grid.cols) * size_t(grid.rows);
  if (skinnedVertices.size() < count || !fitsIndices(cur, count)) return;
  // Without rest positions the drawn ones stand in for them (an unskinned mesh).
  const std::span<const Vec2> rest = unskinnedVertices.size() >= count ? unskinnedVertices : skinnedVertices;
  // Orientation of the unskinned grid: in sprite space (TR − TL) × (BL − TL) is negative.
  const Vec2 tl = rest[0], tr = rest[size_t(grid.cols) - 1], bl = rest[count - size_t(grid.cols)];
  const bool flip = (tr.x - tl.x) * (bl.y - tl.y) - (tr.y - tl.y) * (bl.x - tl.x) > 0;
  appendGrid(project, sheet, sprite, grid, skinnedVertices, rest, flip, opacity, tint, mask, cur);
}

}  // namespace hrt::render

namespace hrt {

using render::Cursor;

void DrawData::clear() {
  vertices.clear();
  indices.clear();
  batches.clear();
  skinned.clear();
  boneMatrices.clear();
  influences.clear();
  items.clear();
}

void appendSpriteQuad(const Project& project, Index sheet, Index sprite, const Affine& matrix, float opacity,
                      const Color& tint, const MaskSpec& mask, DrawData& out) {
  size_t nv = out.vertices.size(), ni = out.indices.size();
  Cursor cur{out, nv, ni};
  appendQuad(project, sheet, sprite, matrix, opacity, tint, mask, cur);
}

void appendSpriteMesh(const Project& project, Index sheet, Index sprite, MeshGrid grid,
                      std::span<const Vec2> skinnedVertices, std::span<const Vec2> unskinnedVertices,
                      float opacity, const Color& tint, const MaskSpec& mask, DrawData& out) {
  size_t nv = out.vertices.size(), ni = out.indices.size();
  Cursor cur{out, nv, ni};
  appendMesh(project, sheet, sprite, grid, skinnedVertices, unskinnedVertices, opacity, tint, mask, cur);
}

}  // namespace hrt
