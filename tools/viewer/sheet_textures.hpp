// Uploads the sheets a clip draws from (per play, at the pose's resolution) to the GL renderer.
#pragma once

#include "hrt/evaluate.hpp"
#include "hrt/gl_renderer.hpp"

namespace hrt::viewer {

// Decodes each sheet once (skipping those already uploaded) and uploads it.
Status uploadClipTextures(const ClipPose& pose, GlRenderer& renderer);

}  // namespace hrt::viewer
