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

// A vertex is split over four streams of the same length (DrawData): where it is, rewritten every
// frame; its colour, rewritten when an opacity or the tint changes; its texture coordinates, only
// when the draw list changes; and where it falls in a matte, for masked draws.
struct VertexPosition {
  float x, y;        // world position (y up), skinned
};

struct VertexUv {
  float u, v;        // texture coordinates in the batch's sheet, 0…1 from the image's top-left
};

struct VertexColor {
  uint8_t r, g, b, a;   // premultiplied colour: tint × the node's opacity
};

struct MatteCoord {
  float mu, mv;      // matte texture coordinates (masked batches; 0 otherwise)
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
  uint32_t firstVertex, vertexCount;   // in DrawData::positions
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

// What one drawn draw's static data was made from: the draw-data builder compares it with the
// previous frame's to tell whether the static streams must be rewritten. The ends are the sizes
// of indices, batches and items after the draw.
struct DrawKey {
  Index node, poseIndex, prop, texture, sprite, matteTexture, matteSprite;
  uint32_t rgba;
  uint32_t cols, rows;
  uint8_t flip, mask;
  uint8_t mesh;              // a deformed drawing's planned mesh, not a quad (their triangles differ)
  uint32_t indexEnd, batchEnd, itemEnd;
};

struct VertexRange {
  uint32_t first = 0, end = 0;
  bool empty() const { return first >= end; }
};

// One frame's draw data in three parts. An engine uploads the dynamic part every frame, the
// colours when `colorVersion` differs from the one it last uploaded, and the static part when
// `staticVersion` does.
struct HRT_API DrawData {
  // Dynamic: rewritten every frame.
  std::vector<VertexPosition> positions;
  std::vector<MatteCoord> matteCoords;   // one per vertex; those outside maskedVertices stay 0
  VertexRange maskedVertices;            // the vertices of masked draws: their matte coordinates change per frame
  std::vector<SkinnedDraw> skinned;
  std::vector<Affine> boneMatrices;
  std::vector<VertexInfluence> influences;
  // Rewritten when a draw's opacity or the tint changes, or the static part does.
  std::vector<VertexColor> colors;       // one per vertex
  uint64_t colorVersion = 0;
  // Static: rewritten only when what is drawn changes (draws, sprites, masks or winding).
  std::vector<VertexUv> uvs;             // one per vertex
  std::vector<uint32_t> indices;         // triangles, counter-clockwise in world space
  std::vector<RenderBatch> batches;
  std::vector<DrawnItem> items;          // one per draw that produced triangles, in draw order
  // Each version changes whenever its streams do, to a value no other DrawData of the process has
  // held (a copy holds the same streams and the same values). 0 means never built: draw data
  // filled by hand keeps it, and renderers then upload everything.
  uint64_t staticVersion = 0;

  size_t vertexCount() const { return positions.size(); }
  // Empties every stream (capacity kept) and changes both versions; appending then starts afresh.
  void clear();
  // A frame built in several appends (ClipInstance splices its props' draws in this way):
  // beginFrame, DrawDataBuilder::append any number of times, endFrame. Between the two, draws
  // equal to the previous frame's leave the static streams (and colours) as they are.
  void beginFrame();
  void endFrame();

  // The builder's bookkeeping: where this frame's data ends so far, and the previous frame's keys.
  struct Cursor {
    size_t vertices = 0, indices = 0, batches = 0, items = 0, keys = 0;
    bool matching = false;   // every draw so far equals the previous frame's: static streams untouched
    bool inFrame = false;
    bool colorsChanged = false;   // this frame has taken a new colorVersion
  } cursor;
  std::vector<DrawKey> keys;
  const void* keyedProject = nullptr;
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
  // Fills `out` from an evaluated pose (beginFrame, append of every draw, endFrame): the
  // positions and matte coordinates always, the static streams only where the draws differ from
  // the frame `out` held. Allocates nothing once `out` has grown to the clip's largest frame.
  void build(const ClipPose& pose, DrawData& out);
  // Appends draws [firstDraw, firstDraw + drawCount) of `pose` to `out`: between beginFrame and
  // endFrame, or after clear() (then everything is written). Their DrawnItems get `prop`.
  void append(const ClipPose& pose, size_t firstDraw, size_t drawCount, DrawData& out, Index prop = kNoIndex);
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
