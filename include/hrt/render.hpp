// render/: an evaluated frame turned into what a GPU draws — batches of textured triangles with
// premultiplied colours and cutter-matte parameters — and a deterministic software rasteriser.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "hrt/export.hpp"
#include "hrt/deform.hpp"
#include "hrt/error.hpp"
#include "hrt/evaluate.hpp"

namespace hrt {

struct Color {   // straight (not premultiplied) RGBA, 0…1
  float r = 1, g = 1, b = 1, a = 1;
};

struct RenderVertex {
  float x, y;        // world position (y up), skinned
  float u, v;        // texture coordinates in the batch's sheet, 0…1 from the image's top-left
  float mu, mv;      // matte texture coordinates (masked batches; 0 otherwise)
  uint8_t r, g, b, a;   // premultiplied colour: tint × the node's opacity
};

// Consecutive triangles drawn with one texture and one mask setting.
struct RenderBatch {
  Index sheet;               // Project::sheets: the texture
  uint32_t firstIndex;       // into DrawData::indices
  uint32_t indexCount;
  MaskMode mask;             // None, Cutter (× 1 − matte α) or InverseCutter (× matte α)
  Index matteSheet;          // texture of the matte (the same sheet, as the reference requires)
  float matteRect[4];        // matte sprite's UV rect u0, v0, u1, v1: matte UVs are clamped to it
};

// Per draw, what an engine needs to skin on the GPU instead (vertices in DrawData are skinned on
// the CPU already). Bone matrices are 2×3 affine, column vectors.
struct SkinnedDraw {
  Index draw;                // index into ClipPose::draws()
  uint32_t firstVertex, vertexCount;   // in DrawData::vertices
  uint32_t firstMatrix, matrixCount;   // in DrawData::boneMatrices: slot 0 identity, then pre/mid/post per bone
  uint32_t firstInfluence;   // in DrawData::influences, one per vertex
};

// Matrix slots a VertexInfluence can name: a draw deformed by more than 21,845 bones (1 + 3 per
// bone) gets no SkinnedDraw, only its CPU-skinned vertices.
inline constexpr size_t kMaxSkinSlots = 65536;

struct VertexInfluence {     // two (matrix slot, weight) pairs into the draw's matrix range
  uint16_t slot[2];
  float weight[2];
  float restX, restY;        // the unskinned world position the matrices apply to
};

// Which triangles one draw produced (for picking and inspection).
struct DrawnItem {
  Index poseIndex;           // ClipPose::nodes() of the pose it was built from
  Index node;                // skeleton node
  uint32_t firstIndex, indexCount;   // in DrawData::indices
  Index prop = kNoIndex;     // set by ClipInstance for its props' draws
};

struct HRT_API DrawData {
  std::vector<RenderVertex> vertices;
  std::vector<uint32_t> indices;     // triangles, counter-clockwise in world space
  std::vector<RenderBatch> batches;
  std::vector<SkinnedDraw> skinned;
  std::vector<Affine> boneMatrices;
  std::vector<VertexInfluence> influences;
  std::vector<DrawnItem> items;      // one per draw that produced triangles, in draw order
  void clear();                      // keeps capacity
};

inline constexpr int32_t kMinMeshStep = 1, kMaxMeshStep = 1000;

struct DrawSettings {
  int32_t step = 20;         // discretization step of deformed drawings (reference default 20), clamped to 1 … 1000
  Color tint;                // multiplies every vertex colour
  bool gpuSkinning = false;  // also fill skinned / boneMatrices / influences
};

// Builds draw data for poses of one clip. Bone weights and skin plans (the per-sprite grids of
// deformed drawings) are the clip's ClipData for the looks of `configured` (same clip, resolution
// and skins as the poses it will be given) and the settings' step: built by the first builder of
// those looks and shared by all of them. A builder itself holds only scratch space.
class HRT_API DrawDataBuilder {
 public:
  DrawDataBuilder(const ClipPose& configured, const DrawSettings& settings);
  DrawDataBuilder(const DrawDataBuilder& other);
  DrawDataBuilder& operator=(const DrawDataBuilder& other);
  DrawDataBuilder(DrawDataBuilder&&) noexcept;
  DrawDataBuilder& operator=(DrawDataBuilder&&) noexcept;
  ~DrawDataBuilder();
  // Fills `out` (cleared first) from an evaluated pose. Allocates nothing once `out` has grown to
  // the clip's largest frame.
  void build(const ClipPose& pose, DrawData& out);
  // Appends draws [firstDraw, firstDraw + drawCount) of `pose` to `out` without clearing it (an
  // instance splices its props' draws in between this way).
  void append(const ClipPose& pose, size_t firstDraw, size_t drawCount, DrawData& out);
  const DrawSettings& settings() const;
  // Bytes of scratch space this builder holds (not the shared ClipData).
  size_t scratchBytes() const;

 private:
  struct Impl;   // src/render/draw_data.cpp
  std::unique_ptr<Impl> impl_;
};

// Lower-level building blocks, shared with tests that draw reference data: one sprite quad (or a
// mesh of already skinned vertices, row-major from the quad's top-left corner) appended to `out`,
// merged into the last batch when texture and mask agree.
struct MaskSpec {
  MaskMode mode = MaskMode::None;
  Index matteSprite = kNoIndex;
  Affine matteMatrix;        // matte sprite pixels → world
};
HRT_API void appendSpriteQuad(const Project& project, Index sheet, Index sprite, const Affine& matrix, float opacity,
                      const Color& tint, const MaskSpec& mask, DrawData& out);
HRT_API void appendSpriteMesh(const Project& project, Index sheet, Index sprite, MeshGrid grid,
                      std::span<const Vec2> skinnedVertices, std::span<const Vec2> unskinnedVertices,
                      float opacity, const Color& tint, const MaskSpec& mask, DrawData& out);

// A premultiplied RGBA8 image, rows top to bottom.
struct RasterImage {
  int32_t width = 0, height = 0;
  std::vector<uint8_t> rgba;
};

// The image as PNG bytes, colour un-premultiplied (straight-alpha RGBA, what viewers and editors
// expect). Errors for a size that does not match rgba or cannot be encoded.
HRT_API Result<std::string> encodePng(const RasterImage& image);

// Deterministic software rasteriser: bilinear filtering with clamp-to-edge, premultiplied blending
// (ONE, ONE_MINUS_SRC_ALPHA), matte sampling as reference §11 describes.
class HRT_API SoftwareRasterizer {
 public:
  // Textures by sheet index; null entries draw nothing. Pixels are premultiplied RGBA8.
  void setTexture(Index sheet, const RasterImage* image);
  // Draws `data` into `target`, mapping world (x, y) to pixels with `worldToPixel` (pixel y down).
  void draw(const DrawData& data, const Affine& worldToPixel, RasterImage& target) const;

 private:
  std::vector<const RasterImage*> textures_;
};

// The world rectangle covered by the vertices of `data` (empty: x0 > x1).
struct HRT_API Bounds {
  double x0 = 1, y0 = 1, x1 = 0, y1 = 0;
  bool empty() const { return x0 > x1 || y0 > y1; }
  void add(const Bounds& b);
};
HRT_API Bounds boundsOf(const DrawData& data);
// The union of the bounds of every whole frame of `clip` (resolution and settings as given).
HRT_API Bounds clipBounds(const Project& project, Index clip, std::string_view resolution = {},
                  const DrawSettings& settings = {});

// Collider shapes of a frame (reference §15): the convex hull of every vertex, counter-clockwise;
// and the outlines of the union of every triangle (outer rings counter-clockwise, holes
// clockwise), computed in 1/1024 fixed point as the reference does.
HRT_API void convexHull(const DrawData& data, std::vector<Vec2>& out);
HRT_API void outlinePolygons(const DrawData& data, std::vector<std::vector<Vec2>>& out);
// The front-most item whose triangles contain world point (x, y), or null.
HRT_API const DrawnItem* itemAt(const DrawData& data, double x, double y);

// worldToPixel for a world rectangle (y up) shown in a width × height image.
HRT_API Affine viewTransform(double x0, double y0, double x1, double y1, int32_t width, int32_t height);

}  // namespace hrt
