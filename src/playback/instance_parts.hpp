// What a ClipInstance keeps per clip it has played and per prop it carries.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "hrt/playback.hpp"

namespace hrt {

struct ClipInstance::Slot {
  Slot(const Project& project, Index clipIndex) : clip(clipIndex), pose(project, clipIndex) {}
  Index clip;
  ClipPose pose;
  std::unique_ptr<DrawDataBuilder> builder;   // made on first draw; dropped when looks change
  std::vector<Cue> cues;                      // sounds and markers, sorted by frame
};

struct ClipInstance::Prop {
  Prop(const Project& project, Index propsClip) : slot(project, propsClip) {}
  Slot slot;
  Index play = 0;                   // the <prop> within the props clip
  std::string anchorName, parentPlay;
  Timeline timeline;
  Index anchorClip = kNoIndex;      // the clip anchorPose was looked up in
  Index anchorPose = kNoIndex;      // in the current clip's pose, or kNoIndex (hidden)
  size_t splice = 0;                // its draws go before this draw of the current pose
  size_t firstDraw = 0, drawCount = 0;   // its <prop>'s draws within its own pose
};

}  // namespace hrt
