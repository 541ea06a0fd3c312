// Quads and meshes appended to draw data (reference §8, §11, §12): a sprite's grid of vertices with
// its UVs, premultiplied colour and matte UVs, its triangles, merged into the last batch when texture
// and mask agree. What the draw-data builder and the public appendSpriteQuad / appendSpriteMesh use.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "hrt/render.hpp"

namespace hrt::render {

struct Rgba8 {
  uint8_t r, g, b, a;
};

// Straight tint × opacity, premultiplied, rounded to the nearest byte (reference §12).
Rgba8 vertexColor(const Color& tint, float opacity);

// Where the next vertices and indices go: [0, nv) and [0, ni) of `out` hold the data written so
// far. Elements past them (left from the previous frame by DrawDataBuilder::build) are written
// over before the vectors grow, so growing never zero-fills what is about to be written.
struct Cursor {
  DrawData& out;
  size_t& nv;
  size_t& ni;
  RenderVertex* vertices(size_t n) {
    if (nv + n > out.vertices.size()) out.vertices.resize(nv + n);
    RenderVertex* p = out.vertices.data() + nv;
    nv += n;
    return p;
  }
  uint32_t* indices(size_t n) {
    if (ni + n > out.indices.size()) out.indices.resize(ni + n);
    uint32_t* p = out.indices.data() + ni;
    ni += n;
    return p;
  }
};

// How a masked draw's vertices map into its matte (§11), worked out once per draw. A cutter without
// a matte drawing cuts nothing (mode None); an inverse cutter without one hides the draw.
struct MatteMap {
  MaskMode mode = MaskMode::None;
  bool hidden = false;
  Index sheet = kNoIndex;              // the texture holding the matte
  float rect[4] = {0, 0, 0, 0};        // its UV rect
  Affine toMatte{0, 0, 0, 0, 0, 0};
  double uc = 0, vc = 0, w = 1, h = 1; // the rect's centre in UVs, the texture's size
  // The matte UVs of a vertex at `rest` (its unskinned position).
  void uv(Vec2 rest, float& mu, float& mv) const;
};
MatteMap matteMap(const Project& project, Index sheet, const MaskSpec& mask);

// Appends `count` indices to the last batch when it has the same texture and mask, else starts one.
void addIndices(DrawData& out, Index sheet, MaskMode mode, Index matteSheet, const float rect[4], uint32_t first,
                uint32_t count);
bool validSprite(const Project& project, Index sheet, Index sprite);
// Whether `vertexCount` more vertices keep every index within 32 bits.
bool fitsIndices(const Cursor& cur, size_t vertexCount);
// The DrawnItem of a draw whose triangles start at `firstIndex` (none when it drew nothing).
void recordItem(const DrawItem& d, uint32_t firstIndex, Cursor& cur);
void appendQuad(const Project& project, Index sheet, Index sprite, const Affine& matrix, float opacity,
                const Color& tint, const MaskSpec& mask, Cursor& cur);
void appendMesh(const Project& project, Index sheet, Index sprite, MeshGrid grid, std::span<const Vec2> skinnedVertices,
                std::span<const Vec2> unskinnedVertices, float opacity, const Color& tint, const MaskSpec& mask,
                Cursor& cur);

}  // namespace hrt::render
