// The bone weights of one clip for one resolution/skin setting and one discretization step (part of
// the clip's ClipData): every (node, sprite) the clip deforms, weighed once at the first frame that
// node draws that sprite (reference §10, keyed per node rather than per sprite so that it never
// depends on playback history). Shared by every DeformWeights and DrawDataBuilder of those looks.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <unordered_map>
#include <vector>

#include "hrt/deform.hpp"

namespace hrt::eval {

struct WeightEntry {
  Range weights;             // into WeightTable::weights, cols × rows of the sprite's grid
  Index sprite, sheet;       // what the node draws with these weights
};

struct WeightTable {
  int32_t step = 0;
  std::vector<VertexWeight> weights;
  std::vector<WeightEntry> entries;
  std::unordered_map<uint64_t, Index> entryOf;   // (pose index, sprite key) → entry

  static uint64_t key(Index poseIndex, Index spriteKey) { return (uint64_t{poseIndex} << 32) | spriteKey; }
  // The entry of a draw of a pose of this clip and these looks, or kNoIndex (not deformed, or not
  // met at its weight frame).
  Index find(const ClipPose& pose, const DrawItem& draw) const;
  std::span<const VertexWeight> weightsOf(Index entry) const {
    return std::span(weights).subspan(entries[entry].weights.first, entries[entry].weights.count);
  }
};

// The table for `configured`'s clip, resolution and skins at `step`, from the Project's ClipData
// (built on first use, thread-safe).
std::shared_ptr<const WeightTable> sharedWeights(const ClipPose& configured, int32_t step);

// The looks a pose's ClipData depends on beyond its clip: its sheets per play and skins per group.
struct PoseLooks {
  std::span<const uint32_t> sheets, skins;
};
PoseLooks poseLooks(const ClipPose& pose);

}  // namespace hrt::eval
