// Quads and meshes appended to draw data (reference §8, §11, §12): a sprite's grid of vertices with
// its UVs, premultiplied colour and matte UVs, its triangles, merged into the last batch when texture
// and mask agree, and the static streams left as they are where a draw equals the previous frame's.
// What the draw-data builder and the public appendSpriteQuad / appendSpriteMesh use.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "hrt/render.hpp"

namespace hrt::render {

// Straight tint × opacity, premultiplied, rounded to the nearest byte (reference §12).
VertexColor vertexColor(const Color& tint, float opacity);

// What a draw is, for its key: the draw it came from (kNoIndex for appendSpriteQuad / Mesh).
struct DrawOrigin {
  Index node = kNoIndex, poseIndex = kNoIndex, prop = kNoIndex;
  bool recordItem = false;   // add a DrawnItem for it
};

// Writes one draw at the end of `out`'s frame so far. Positions (and a masked draw's matte
// coordinates) are always written; its colour when it differs from the previous frame's draw at
// this place; UVs, indices, its batch, item and key only when that draw differs otherwise
// (rewrite()). Elements past the frame so far are the previous
// frame's, written over before a vector grows, so growing never zero-fills what is about to be
// written.
class DrawWriter {
 public:
  DrawWriter(DrawData& out, const Project& project, const DrawKey& key, const float matteRect[4],
             uint32_t indexCount, const DrawOrigin& origin);
  bool rewrite() const { return rewrite_; }
  uint32_t base() const { return base_; }   // the draw's first vertex
  VertexPosition* positions() { return out_.positions.data() + base_; }
  MatteCoord* matteCoords() { return out_.matteCoords.data() + base_; }
  VertexUv* uvs();         // rewrite() only
  uint32_t* indices();     // rewrite() only
  void finish();

 private:
  DrawData& out_;
  DrawKey key_;
  float rect_[4];
  uint32_t base_, vertexCount_, indexCount_;
  bool rewrite_, recolor_ = false, recordItem_;
};

// Whether `vertexCount` more vertices and `indexCount` more indices keep every index within 32 bits.
bool fitsIndices(const DrawData& out, size_t vertexCount, size_t indexCount);
// Where the static streams stop being the previous frame's: cut to this frame's data so far, and
// appended to from then on (staticVersion changes).
void diverge(DrawData& out);
// A staticVersion or colorVersion no DrawData of this process has held.
uint64_t newDrawVersion();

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

bool validSprite(const Project& project, Index sheet, Index sprite);
// The colour as the 32-bit word a DrawKey holds.
uint32_t packedColor(VertexColor color);
void appendQuad(const Project& project, Index sheet, Index sprite, const Affine& matrix, float opacity,
                const Color& tint, const MaskSpec& mask, const DrawOrigin& origin, DrawData& out);

}  // namespace hrt::render
