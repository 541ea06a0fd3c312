// OpenGL 3.3 core backend (library target hrt_gl, built when OpenGL and libepoxy are found): draws
// DrawData the way SoftwareRasterizer does — premultiplied textures and blending (ONE,
// ONE_MINUS_SRC_ALPHA), bilinear clamp-to-edge sampling, cutter (× 1 − matte α) and inverse
// cutter (× matte α) with the matte UV clamped to the batch's matteRect — and can skin deformed
// drawings on the GPU from DrawData::skinned / boneMatrices / influences.
//
// Every call needs the OpenGL 3.3 core (or later) context current that was current when the
// renderer was created. No call allocates once buffers have grown to the largest frame drawn.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "hrt/export.hpp"
#include "hrt/error.hpp"
#include "hrt/render.hpp"

namespace hrt {

class HRT_API GlRenderer {
 public:
  // Compiles the shaders and creates the buffers in the current context.
  static Result<std::unique_ptr<GlRenderer>> create();
  ~GlRenderer();
  GlRenderer(const GlRenderer&) = delete;
  GlRenderer& operator=(const GlRenderer&) = delete;

  // Uploads premultiplied RGBA8 pixels (rows top to bottom) as the texture of a sheet, replacing
  // any earlier one. Null pixels or a non-positive size remove it: its batches then draw nothing.
  void setTexture(Index sheet, int32_t width, int32_t height, const uint8_t* rgba);
  void clearTextures();
  bool hasTexture(Index sheet) const;

  // Draws `data` into the bound framebuffer over a viewport of width × height pixels at (0, 0),
  // with world (x, y) mapped to pixels (y down, from the top-left) by `worldToPixel`, blending
  // over what is there. With `gpuSkinning` and a DrawData built with DrawSettings::gpuSkinning,
  // deformed vertices are skinned in the vertex shader from their rest positions and bone
  // matrices; otherwise the CPU-skinned positions are drawn.
  // Positions (and masked vertices' matte coordinates) are uploaded on every call; colours only
  // when data.colorVersion is not the one uploaded last, and UVs, matte coordinates and indices
  // when data.staticVersion is not.
  void draw(const DrawData& data, const Affine& worldToPixel, int32_t width, int32_t height,
            bool gpuSkinning = false);
  // Bytes the last draw() uploaded to buffers (textures not counted).
  size_t uploadedBytes() const;

  struct Impl;

 private:
  explicit GlRenderer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// An offscreen RGBA8 framebuffer, for screenshots and tests: bind it, clear, draw, read back.
class HRT_API GlImageTarget {
 public:
  GlImageTarget() = default;
  ~GlImageTarget();
  GlImageTarget(const GlImageTarget&) = delete;
  GlImageTarget& operator=(const GlImageTarget&) = delete;

  // (Re)creates the framebuffer at this size and binds it with a matching viewport.
  Status resize(int32_t width, int32_t height);
  void bind() const;
  // Fills it with a premultiplied RGBA8 colour.
  void clear(const uint8_t rgba[4]) const;
  // Reads the pixels back, rows top to bottom, premultiplied as drawn.
  void read(RasterImage& out) const;
  int32_t width() const { return width_; }
  int32_t height() const { return height_; }

 private:
  void release();
  uint32_t framebuffer_ = 0, colour_ = 0;
  int32_t width_ = 0, height_ = 0;
};

}  // namespace hrt
