// Draw data: an evaluated frame as batches of textured triangles (reference §8, §10, §11, §12).
#include <algorithm>
#include <cmath>
#include <limits>

#include "model/affine.hpp"
#include "eval/skin_blend.hpp"
#include "hrt/render.hpp"
#include "render/draw_data_internal.hpp"

namespace hrt {

namespace render {

void poseBoneMatrices(const ClipPose& pose, std::span<BoneMatrices> out) {
  const auto bones = pose.bones();
  const size_t n = std::min(out.size(), bones.size());
  for (size_t i = 0; i < n; ++i) out[i] = boneMatrices(bones[i]);
}

// skinVertices with each bone's matrices computed once per frame (eval::blendedMatrix keeps the
// arithmetic, and so the results, identical).
void skinGrid(std::span<const BoneMatrices> bones, std::span<const VertexWeight> weights,
              std::span<const Vec2> rest, std::span<Vec2> out) {
  const size_t n = std::min(rest.size(), out.size());
  for (size_t i = 0; i < n; ++i) {
    const Vec2 v = rest[i];
    if (i >= weights.size() || weights[i].bone[0] == kNoIndex) {
      out[i] = v;
      continue;
    }
    const Affine m = eval::blendedMatrix(weights[i], [&](Index b) -> const BoneMatrices& { return bones[b]; });
    model::apply(m, v.x, v.y, out[i].x, out[i].y);
  }
}

}  // namespace render

namespace {

uint8_t toByte(double v) {
  if (!(v > 0)) return 0;
  if (v >= 1) return 255;
  return static_cast<uint8_t>(std::lround(v * 255.0));
}

struct Rgba8 {
  uint8_t r, g, b, a;
};

// Straight tint × opacity, premultiplied, rounded to the nearest byte (reference §12).
Rgba8 vertexColor(const Color& tint, float opacity) {
  const double a = std::clamp(static_cast<double>(tint.a), 0.0, 1.0) * std::clamp(static_cast<double>(opacity), 0.0, 1.0);
  return {toByte(tint.r * a), toByte(tint.g * a), toByte(tint.b * a), toByte(a)};
}

struct UvRect {
  double u0, v0, u1, v1;
};

UvRect uvRect(const Sprite& s, double sheetW, double sheetH) {
  return {s.x / sheetW, s.y / sheetH, (s.x + s.w) / sheetW, (s.y + s.h) / sheetH};
}

// A sheet's pixel size as divisors (a sheet without a size cannot produce finite UVs otherwise).
void sheetSize(const Sheet& sheet, double& w, double& h) {
  w = sheet.width > 0 ? sheet.width : 1;
  h = sheet.height > 0 ? sheet.height : 1;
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

// The shared part of quads and meshes: a cols × rows grid, row-major from the sprite's top-left.
// `world` are the (skinned) positions drawn, `rest` the positions before skinning (matte UVs,
// winding). `flip`: the grid is mirrored in world space, so the triangles are wound the other way.
void appendGrid(const Project& project, Index sheet, Index sprite, MeshGrid grid, std::span<const Vec2> world,
                std::span<const Vec2> rest, bool flip, float opacity, const Color& tint, const MaskSpec& mask,
                DrawData& out) {
  const Sprite& s = project.sprites[sprite];
  double sheetW, sheetH;
  sheetSize(project.sheets[sheet], sheetW, sheetH);
  const UvRect uv = uvRect(s, sheetW, sheetH);

  // Mask (§11): a cutter without a matte drawing cuts nothing; an inverse cutter without one hides
  // everything.
  MaskMode mode = mask.mode;
  const bool hasMatte = mask.matteSprite != kNoIndex && mask.matteSprite < project.sprites.size();
  if (mode != MaskMode::None && !hasMatte) {
    if (mode == MaskMode::InverseCutter) return;
    mode = MaskMode::None;
  }
  float matteRect[4] = {0, 0, 0, 0};
  Index matteSheet = kNoIndex;
  Affine toMatte{0, 0, 0, 0, 0, 0};
  double uc = 0, vc = 0;
  if (mode != MaskMode::None) {
    const UvRect m = uvRect(project.sprites[mask.matteSprite], sheetW, sheetH);
    matteRect[0] = static_cast<float>(m.u0);
    matteRect[1] = static_cast<float>(m.v0);
    matteRect[2] = static_cast<float>(m.u1);
    matteRect[3] = static_cast<float>(m.v1);
    matteSheet = sheet;
    toMatte = model::inverse(mask.matteMatrix);
    uc = (m.u0 + m.u1) * 0.5;
    vc = (m.v0 + m.v1) * 0.5;
  }

  const Rgba8 color = vertexColor(tint, opacity);
  const auto cols = static_cast<uint32_t>(grid.cols), rows = static_cast<uint32_t>(grid.rows);
  const auto base = static_cast<uint32_t>(out.vertices.size());
  const double du = (uv.u1 - uv.u0) / (cols - 1), dv = (uv.v1 - uv.v0) / (rows - 1);
  out.vertices.resize(size_t{base} + size_t{cols} * rows);
  RenderVertex* vx = out.vertices.data() + base;
  for (uint32_t r = 0; r < rows; ++r) {
    const auto v = static_cast<float>(r + 1 == rows ? uv.v1 : uv.v0 + dv * r);
    for (uint32_t c = 0; c < cols; ++c, ++vx) {
      const size_t i = size_t{r} * cols + c;
      vx->x = static_cast<float>(world[i].x);
      vx->y = static_cast<float>(world[i].y);
      vx->u = static_cast<float>(c + 1 == cols ? uv.u1 : uv.u0 + du * c);
      vx->v = v;
      vx->mu = 0;
      vx->mv = 0;
      if (mode != MaskMode::None) {
        double mx, my;
        model::apply(toMatte, rest[i].x, rest[i].y, mx, my);
        vx->mu = static_cast<float>(uc + mx / sheetW);
        vx->mv = static_cast<float>(vc - my / sheetH);
      }
      vx->r = color.r;
      vx->g = color.g;
      vx->b = color.b;
      vx->a = color.a;
    }
  }

  const auto first = static_cast<uint32_t>(out.indices.size());
  out.indices.resize(size_t{first} + 6 * size_t{cols - 1} * (rows - 1));
  uint32_t* idx = out.indices.data() + first;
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
  addIndices(out, sheet, mode, matteSheet, matteRect, first, static_cast<uint32_t>(out.indices.size()) - first);
}

bool validSprite(const Project& project, Index sheet, Index sprite) {
  return sheet < project.sheets.size() && sprite < project.sprites.size();
}

bool fitsIndices(const DrawData& out, size_t vertexCount) {
  return out.vertices.size() + vertexCount <= std::numeric_limits<uint32_t>::max();
}

void recordItem(const DrawItem& d, uint32_t firstIndex, DrawData& out) {
  const auto count = static_cast<uint32_t>(out.indices.size()) - firstIndex;
  if (count > 0) out.items.push_back({d.poseIndex, d.node, firstIndex, count, kNoIndex});
}

}  // namespace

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
  if (!validSprite(project, sheet, sprite) || !fitsIndices(out, 4)) return;
  const Sprite& s = project.sprites[sprite];
  const double hw = s.w * 0.5, hh = s.h * 0.5;   // the fx renderer's half-sizes (§8)
  Vec2 corners[4];
  model::apply(matrix, -hw, hh, corners[0].x, corners[0].y);    // top-left
  model::apply(matrix, hw, hh, corners[1].x, corners[1].y);     // top-right
  model::apply(matrix, -hw, -hh, corners[2].x, corners[2].y);   // bottom-left
  model::apply(matrix, hw, -hh, corners[3].x, corners[3].y);    // bottom-right
  const bool flip = matrix.a * matrix.d - matrix.b * matrix.c < 0;
  appendGrid(project, sheet, sprite, MeshGrid{2, 2}, corners, corners, flip, opacity, tint, mask, out);
}

void appendSpriteMesh(const Project& project, Index sheet, Index sprite, MeshGrid grid,
                      std::span<const Vec2> skinnedVertices, std::span<const Vec2> unskinnedVertices,
                      float opacity, const Color& tint, const MaskSpec& mask, DrawData& out) {
  if (!validSprite(project, sheet, sprite) || grid.cols < 2 || grid.rows < 2) return;
  const size_t count = size_t(grid.cols) * size_t(grid.rows);
  if (skinnedVertices.size() < count || !fitsIndices(out, count)) return;
  // Without rest positions the drawn ones stand in for them (an unskinned mesh).
  const std::span<const Vec2> rest = unskinnedVertices.size() >= count ? unskinnedVertices : skinnedVertices;
  // Orientation of the unskinned grid: in sprite space (TR − TL) × (BL − TL) is negative.
  const Vec2 tl = rest[0], tr = rest[size_t(grid.cols) - 1], bl = rest[count - size_t(grid.cols)];
  const bool flip = (tr.x - tl.x) * (bl.y - tl.y) - (tr.y - tl.y) * (bl.x - tl.x) > 0;
  appendGrid(project, sheet, sprite, grid, skinnedVertices, rest, flip, opacity, tint, mask, out);
}

DrawDataBuilder::DrawDataBuilder(const ClipPose& configured, const DrawSettings& settings)
    : settings_(settings), weights_(configured, settings.step) {}

void DrawDataBuilder::build(const ClipPose& pose, DrawData& out) {
  out.clear();
  append(pose, 0, pose.draws().size(), out);
}

void DrawDataBuilder::append(const ClipPose& pose, size_t firstDraw, size_t drawCount, DrawData& out) {
  const Project& pr = pose.project();
  const auto draws = pose.draws();
  const size_t boneCount = pose.bones().size();
  bool bonesReady = false;
  const size_t endDraw = std::min(draws.size(), firstDraw + drawCount);
  for (size_t di = firstDraw; di < endDraw; ++di) {
    const DrawItem& d = draws[di];
    if (!validSprite(pr, d.sheet, d.sprite)) continue;
    const MaskSpec mask{d.mask, d.matteSprite, d.matteMatrix};
    const auto firstIndex = static_cast<uint32_t>(out.indices.size());
    if (d.bones.count == 0) {
      appendSpriteQuad(pr, d.sheet, d.sprite, d.matrix, d.opacity, settings_.tint, mask, out);
      recordItem(d, firstIndex, out);
      continue;
    }

    // A deformed drawing (§10): the tessellated quad, skinned with the bones' matrices of this frame.
    if (!bonesReady) {
      if (scratchBones_.size() < boneCount) scratchBones_.resize(boneCount);
      render::poseBoneMatrices(pose, std::span(scratchBones_).first(boneCount));
      bonesReady = true;
    }
    const Sprite& s = pr.sprites[d.sprite];
    const MeshGrid grid = meshGrid(s.w, s.h, weights_.step());
    const size_t count = size_t(grid.cols) * size_t(grid.rows);
    std::span<const VertexWeight> weights = weights_.weightsFor(pose, d);
    if (weights.size() != count) {   // not met at its weight frame (another skin): weigh it now
      if (scratchWeights_.size() < count) scratchWeights_.resize(count);
      const std::span<VertexWeight> w = std::span(scratchWeights_).first(count);
      computeWeights(pose, d, grid, w);
      weights = w;
    }
    if (scratchVertices_.size() < 2 * count) scratchVertices_.resize(2 * count);
    const std::span<Vec2> rest = std::span(scratchVertices_).first(count);
    const std::span<Vec2> skinned = std::span(scratchVertices_).subspan(count, count);
    gridVertices(d, s, grid, rest);
    render::skinGrid(std::span(scratchBones_).first(boneCount), weights, rest, skinned);
    const size_t firstVertex = out.vertices.size();
    appendSpriteMesh(pr, d.sheet, d.sprite, grid, skinned, rest, d.opacity, settings_.tint, mask, out);
    recordItem(d, firstIndex, out);
    if (!settings_.gpuSkinning || out.vertices.size() == firstVertex) continue;

    // What a GPU needs to skin the same vertices: slot 0 identity, bone k of the draw's list at
    // 1 + 3k + region (pre, mid, post), two influences and the rest position per vertex.
    const auto list = pose.boneIndices().subspan(d.bones.first, d.bones.count);
    if (scratchSlots_.size() < boneCount) scratchSlots_.resize(boneCount);
    SkinnedDraw sd{};
    sd.draw = static_cast<Index>(di);
    sd.firstVertex = static_cast<uint32_t>(firstVertex);
    sd.vertexCount = static_cast<uint32_t>(count);
    sd.firstMatrix = static_cast<uint32_t>(out.boneMatrices.size());
    sd.matrixCount = static_cast<uint32_t>(1 + 3 * list.size());
    sd.firstInfluence = static_cast<uint32_t>(out.influences.size());
    out.skinned.push_back(sd);
    out.boneMatrices.push_back(Affine{});
    for (size_t k = 0; k < list.size(); ++k) {
      const BoneMatrices& m = scratchBones_[list[k]];
      out.boneMatrices.push_back(m.pre);
      out.boneMatrices.push_back(m.mid);
      out.boneMatrices.push_back(m.post);
      scratchSlots_[list[k]] = static_cast<uint32_t>(1 + 3 * k);
    }
    for (size_t i = 0; i < count; ++i) {
      const VertexWeight& vw = weights[i];
      VertexInfluence inf{};
      inf.slot[0] = inf.slot[1] = 0;
      inf.weight[0] = inf.weight[1] = 0;
      if (vw.bone[0] == kNoIndex) {
        inf.weight[0] = 1;   // kept at its rest position: the identity
      } else {
        for (int k = 0; k < 2; ++k) {
          if (vw.bone[k] == kNoIndex || vw.bone[k] >= boneCount) continue;
          inf.slot[k] = static_cast<uint16_t>(scratchSlots_[vw.bone[k]] + static_cast<uint32_t>(vw.region[k]));
          inf.weight[k] = vw.weight[k];
        }
      }
      inf.restX = static_cast<float>(rest[i].x);
      inf.restY = static_cast<float>(rest[i].y);
      out.influences.push_back(inf);
    }
  }
}

}  // namespace hrt
