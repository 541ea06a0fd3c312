// Sheet images of a clip → GL textures (sheet_textures.hpp).
#include "sheet_textures.hpp"

#include "hrt/convert.hpp"

namespace hrt::viewer {

Status uploadClipTextures(const ClipPose& pose, GlRenderer& renderer) {
  const Project& project = pose.project();
  const Clip& c = project.clips[pose.clip()];
  for (Index p = 0; p < c.plays.count; ++p) {
    const Index sheet = pose.sheetOfPlay(p);
    if (sheet == kNoIndex || renderer.hasTexture(sheet)) continue;
    Result<SheetPixels> pixels = loadSheetPixels(project, sheet);
    if (!pixels) return pixels.error();
    renderer.setTexture(sheet, pixels->width, pixels->height, pixels->rgba.data());
  }
  return {};
}

}  // namespace hrt::viewer
