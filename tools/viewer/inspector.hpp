// The node inspector: every node of the clip's plays as a tree, and for the selected one its
// evaluated channel values (ClipPose::channelValue), world matrix, z, opacity and sprite.
#pragma once

#include "hrt/evaluate.hpp"

namespace hrt::viewer {

// Draws the inspector window; `selected` is a pose index (kNoIndex: none), updated on click.
void drawInspector(const ClipPose& pose, Index& selected);

}  // namespace hrt::viewer
