// What a ClipInstance keeps per clip it has played and per prop it carries.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "hrt/playback.hpp"

namespace hrt {

struct ClipInstance::Slot {
  // A prop's slot has no sounds: a props clip's sounds are not played.
  Slot(const Project& project, Index clipIndex, bool withSounds);
  // Sounds and markers, sorted by frame: the clip's shared sound cues, or this instance's own
  // table when it has markers on the clip.
  std::span<const Cue> cues() const { return ownCues.empty() ? std::span<const Cue>(*soundCues) : ownCues; }

  Index clip;
  ClipPose pose;
  std::unique_ptr<DrawDataBuilder> builder;   // made on first draw; dropped when looks change
  std::shared_ptr<const std::vector<Cue>> soundCues;   // the clip's (ClipData)
  std::vector<Cue> ownCues;                   // with this instance's markers; empty without
};

struct ClipInstance::Prop {
  Prop(const Project& project, Index propsClip) : slot(project, propsClip, false) {}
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
