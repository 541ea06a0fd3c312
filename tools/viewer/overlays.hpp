// Overlays drawn over the stage with Dear ImGui's background draw list: skeleton, bones, anchors,
// bounding box and draw order, and the node selected in the inspector.
#pragma once

#include "hrt/evaluate.hpp"
#include "hrt/render.hpp"

namespace hrt::viewer {

struct OverlayFlags {
  bool skeleton = false, bones = false, anchors = false, bounds = false, drawOrder = false;
};

// `worldToScreen` maps world units to ImGui's screen coordinates; `data` is what is drawn.
void drawOverlays(const ClipPose& pose, const DrawData& data, const OverlayFlags& flags, const Affine& worldToScreen,
                  Index selectedNode);

}  // namespace hrt::viewer
