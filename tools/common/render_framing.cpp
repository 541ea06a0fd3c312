// Option parsing and automatic framing shared by hrt render and hrt-viewer (render_framing.hpp).
#include "render_framing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "hrt/textures.hpp"

namespace hrt::tools {

bool parseSize(const std::string& s, int32_t& w, int32_t& h) {
  return std::sscanf(s.c_str(), "%dx%d", &w, &h) == 2 && w > 0 && h > 0 && w <= 16384 && h <= 16384;
}

bool parseView(const std::string& s, Bounds& b) {
  return std::sscanf(s.c_str(), "%lf,%lf,%lf,%lf", &b.x0, &b.y0, &b.x1, &b.y1) == 4 && b.x1 > b.x0 &&
         b.y1 > b.y0 && std::isfinite(b.x0 + b.x1 + b.y0 + b.y1);
}

bool parseBackground(const std::string& s, uint8_t rgba[4]) {
  if (s == "transparent") {
    rgba[0] = rgba[1] = rgba[2] = rgba[3] = 0;
    return true;
  }
  unsigned r, g, b;
  if (s.size() != 7 || std::sscanf(s.c_str(), "#%02x%02x%02x", &r, &g, &b) != 3) return false;
  rgba[0] = static_cast<uint8_t>(r);
  rgba[1] = static_cast<uint8_t>(g);
  rgba[2] = static_cast<uint8_t>(b);
  rgba[3] = 255;
  return true;
}

std::string applySkins(const Project& project, ClipPose& pose, const std::vector<std::string>& skins) {
  const Clip& c = project.clips[pose.clip()];
  for (const std::string& s : skins) {
    const size_t eq = s.find('=');
    bool found = false;
    for (Index g = 0; eq != std::string::npos && g < c.groups.count; ++g) {
      if (project.str(project.groups[c.groups.first + g].name) != s.substr(0, eq)) continue;
      for (Index k = c.skins.first; k < c.skins.end(); ++k) {
        if (project.str(project.skins[k].name) == s.substr(eq + 1)) {
          pose.setSkin(g, project.skins[k].id);
          found = true;
        }
      }
    }
    if (!found) return s;
  }
  return {};
}

Status loadClipTextures(const ClipPose& pose, ClipTextures& out) {
  const Project& project = pose.project();
  const Clip& c = project.clips[pose.clip()];
  for (Index p = 0; p < c.plays.count; ++p) {
    if (pose.sheetOfPlay(p) == kNoIndex) continue;
    for (const Index texture : project.texturesOf(pose.sheetOfPlay(p))) {   // the sheet and its pages
      if (out.images.count(texture)) continue;
      Result<SheetPixels> pixels = loadSheetPixels(project, texture);
      if (!pixels) return pixels.error();
      RasterImage& image = out.images[texture];
      image = RasterImage{pixels->width, pixels->height, std::move(pixels->rgba)};
      out.rasterizer.setTexture(texture, &image);
    }
  }
  return {};
}

namespace {

constexpr int32_t kOpaqueGrid = 256;   // cells on the longer side of the quads' box
// Alpha (of 255) that counts as drawn: sheets carry faint noise in their padding (barbmale: up to
// 6/255 far from any drawing), which nobody sees but which would still set the frame.
constexpr uint8_t kOpaqueAlpha = 16;

// The part of `box` where some whole frame of the clip draws a pixel with alpha ≥ kOpaqueAlpha, one grid cell
// of slack on each side; `box` itself when nothing is opaque.
Bounds opaquePart(ClipPose& pose, DrawDataBuilder& builder, DrawData& scratch, const SoftwareRasterizer& rasterizer,
                  const Bounds& box, double length) {
  const double extent = std::max(box.x1 - box.x0, box.y1 - box.y0);
  const double cell = extent / kOpaqueGrid;
  const auto w = std::max<int32_t>(1, static_cast<int32_t>(std::ceil((box.x1 - box.x0) / cell)));
  const auto h = std::max<int32_t>(1, static_cast<int32_t>(std::ceil((box.y1 - box.y0) / cell)));
  const Bounds grid{box.x0, box.y0, box.x0 + w * cell, box.y0 + h * cell};
  const Affine toPixel = viewTransform(grid.x0, grid.y0, grid.x1, grid.y1, w, h);
  std::vector<uint8_t> covered(static_cast<size_t>(w) * static_cast<size_t>(h), 0);
  RasterImage image{w, h, {}};
  for (double frame = 1; frame <= std::max<double>(1, length); frame += 1) {
    pose.evaluate(frame);
    builder.build(pose, scratch);
    image.rgba.assign(covered.size() * 4, 0);
    rasterizer.draw(scratch, toPixel, image);
    for (size_t i = 0; i < covered.size(); ++i) covered[i] |= image.rgba[i * 4 + 3] >= kOpaqueAlpha;
  }
  int32_t x0 = w, y0 = h, x1 = -1, y1 = -1;   // covered cells, pixel rows top to bottom
  for (int32_t y = 0; y < h; ++y) {
    for (int32_t x = 0; x < w; ++x) {
      if (!covered[static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x)]) continue;
      x0 = std::min(x0, x);
      x1 = std::max(x1, x);
      y0 = std::min(y0, y);
      y1 = std::max(y1, y);
    }
  }
  if (x1 < 0) return box;
  const Bounds opaque{grid.x0 + (x0 - 1) * cell, grid.y1 - (y1 + 2) * cell, grid.x0 + (x1 + 2) * cell,
                      grid.y1 - (y0 - 1) * cell};
  return Bounds{std::max(opaque.x0, box.x0), std::max(opaque.y0, box.y0), std::min(opaque.x1, box.x1),
                std::min(opaque.y1, box.y1)};
}

}  // namespace

Bounds drawnBounds(ClipPose& pose, DrawDataBuilder& builder, DrawData& scratch, const SoftwareRasterizer* opaque) {
  const Clip& c = pose.project().clips[pose.clip()];
  Bounds box;
  for (double frame = 1; frame <= std::max<double>(1, c.length); frame += 1) {
    pose.evaluate(frame);
    builder.build(pose, scratch);
    box.add(boundsOf(scratch));
  }
  if (!box.empty() && opaque != nullptr) box = opaquePart(pose, builder, scratch, *opaque, box, c.length);
  return box;
}

Framing frameClip(ClipPose& pose, DrawDataBuilder& builder, DrawData& scratch, const Bounds* givenView,
                  const int32_t* givenSize, const SoftwareRasterizer* opaque) {
  Framing f;
  if (givenView != nullptr) {
    f.view = *givenView;
  } else {
    f.view = drawnBounds(pose, builder, scratch, opaque);
    if (f.view.empty()) f.view = Bounds{-100, -100, 100, 100};
    const double margin = 0.05 * std::max(f.view.x1 - f.view.x0, f.view.y1 - f.view.y0);
    f.view = Bounds{f.view.x0 - margin, f.view.y0 - margin, f.view.x1 + margin, f.view.y1 + margin};
  }
  if (givenSize != nullptr) {
    f.width = givenSize[0];
    f.height = givenSize[1];
  } else {
    const double aspect = (f.view.y1 - f.view.y0) / (f.view.x1 - f.view.x0);
    f.width = std::max(aspect > 1 ? static_cast<int32_t>(std::lround(512 / aspect)) : 512, 1);
    f.height = std::max(aspect > 1 ? 512 : static_cast<int32_t>(std::lround(512 * aspect)), 1);
  }
  if (givenView == nullptr) {
    // Grow the box to the image's aspect so that drawings are not stretched.
    const double sx = (f.view.x1 - f.view.x0) / f.width, sy = (f.view.y1 - f.view.y0) / f.height;
    const double s = std::max(sx, sy);
    const double cx = (f.view.x0 + f.view.x1) / 2, cy = (f.view.y0 + f.view.y1) / 2;
    f.view = Bounds{cx - s * f.width / 2, cy - s * f.height / 2, cx + s * f.width / 2, cy + s * f.height / 2};
  }
  return f;
}

}  // namespace hrt::tools
