// What `hrt render` and `hrt-viewer --screenshot` share, so that both frame a view the same way:
// parsing --size / --view / --background / --skin, and the default view of a clip.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "hrt/error.hpp"
#include "hrt/evaluate.hpp"
#include "hrt/render.hpp"

namespace hrt::tools {

// "WxH", each side 1…16384.
bool parseSize(const std::string& s, int32_t& width, int32_t& height);
// "x0,y0,x1,y1" with x0 < x1, y0 < y1, all finite.
bool parseView(const std::string& s, Bounds& view);
// "#rrggbb" (opaque) or "transparent", as premultiplied RGBA bytes.
bool parseBackground(const std::string& s, uint8_t rgba[4]);
// Applies GROUP=SKIN selections to `pose`; returns the first one that names nothing, or "".
std::string applySkins(const Project& project, ClipPose& pose, const std::vector<std::string>& skins);

// The decoded sheets a clip draws from, in a software rasteriser (what hrt render draws with, and
// what framing measures opaque pixels with).
struct ClipTextures {
  std::map<Index, RasterImage> images;
  SoftwareRasterizer rasterizer;
  ClipTextures() = default;
  ClipTextures(const ClipTextures&) = delete;   // the rasteriser points into `images`
  ClipTextures& operator=(const ClipTextures&) = delete;
};
Status loadClipTextures(const ClipPose& pose, ClipTextures& out);

// The image size and world rectangle a frame is drawn with. `view` and `size` are the options as
// given (empty: automatic): without a view, the clip's bounding box over frames 1…length plus a 5 %
// margin, grown to the image's aspect; without a size, 512 pixels on the longer side. The pose is
// evaluated at every frame when the view is automatic. With `opaque` (a rasteriser holding the
// clip's textures) the box is that of the pixels some frame draws with alpha ≥ 16/255, measured on a
// 256-cell grid over the quads' box: sheets pad their sprites with transparent pixels, which would
// otherwise leave much of the image empty.
struct Framing {
  Bounds view;
  int32_t width = 0, height = 0;
};
// The box frameClip frames without its margin: of the quads of every whole frame, or with `opaque`
// of the pixels drawn (see above). Empty when nothing is drawn.
Bounds drawnBounds(ClipPose& pose, DrawDataBuilder& builder, DrawData& scratch, const SoftwareRasterizer* opaque);
Framing frameClip(ClipPose& pose, DrawDataBuilder& builder, DrawData& scratch, const Bounds* view,
                  const int32_t* size, const SoftwareRasterizer* opaque = nullptr);

}  // namespace hrt::tools
