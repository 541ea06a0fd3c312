// Sheet images of a clip → GL textures (sheet_textures.hpp).
#include "sheet_textures.hpp"

#include "hrt/textures.hpp"

namespace hrt::viewer {

Status uploadClipTextures(const ClipPose& pose, GlRenderer& renderer) {
  const Project& project = pose.project();
  const Clip& c = project.clips[pose.clip()];
  for (Index p = 0; p < c.plays.count; ++p) {
    if (pose.sheetOfPlay(p) == kNoIndex) continue;
    for (const Index texture : project.texturesOf(pose.sheetOfPlay(p))) {   // the sheet and its pages
      if (renderer.hasTexture(texture)) continue;
      Result<SheetPixels> pixels = loadSheetPixels(project, texture);
      if (!pixels) return pixels.error();
      renderer.setTexture(texture, pixels->width, pixels->height, pixels->rgba.data());
    }
  }
  return {};
}

}  // namespace hrt::viewer
