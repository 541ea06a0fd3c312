// Bone deformation of drawings (reference §10): tessellation into a grid, linear-blend weights
// against the bones' rest segments, and skinning with each bone's pre / mid / post matrices.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "hrt/export.hpp"
#include "hrt/evaluate.hpp"

namespace hrt {

struct MeshGrid {
  int32_t cols = 2, rows = 2;   // vertices per row / per column (steps + 1)
};

// The reference grid for a w×h sprite at discretization step N: N steps on the shorter side,
// ⌊N·long/short⌋ on the longer one, at least 1 each.
HRT_API MeshGrid meshGrid(int32_t w, int32_t h, int32_t step);

enum class BoneRegion : uint8_t { Pre, Mid, Post };

// Up to two (bone, region) influences per vertex; bone indexes ClipPose::bones().
struct VertexWeight {
  Index bone[2] = {kNoIndex, kNoIndex};
  BoneRegion region[2] = {BoneRegion::Mid, BoneRegion::Mid};
  float weight[2] = {0, 0};
};

struct BoneMatrices {
  Affine pre, mid, post;   // DS·RS⁻¹, DS·S(dL/rL, 1)·RS⁻¹, DE·RE⁻¹
};
HRT_API BoneMatrices boneMatrices(const BonePose& bone);

// Grid vertices of a draw in world space, before skinning: row-major from the top-left corner
// (−w/2, +h/2) of the sprite quad, left to right, then downwards. out.size() == cols·rows (a
// shorter span gets the first out.size() vertices; an empty grid writes nothing).
HRT_API void gridVertices(const DrawItem& draw, const Sprite& sprite, MeshGrid grid, std::span<Vec2> out);

// Weights of the grid vertices of `draw` against the bones of `pose` (both at the same frame), for
// the first min(out.size(), cols·rows) vertices; a draw that is not the pose's (sprite or bone
// range out of bounds) gets no influences.
HRT_API void computeWeights(const ClipPose& pose, const DrawItem& draw, MeshGrid grid,
                    std::span<VertexWeight> out);

// Skinned positions: (w1·M1 + w2·M2)·v for the grid vertices of `draw` at `pose`'s frame; a vertex
// without weights, or with a bone the pose does not have, keeps its rest position. Writes nothing
// for a sprite index the project does not have.
HRT_API void skinVertices(const ClipPose& pose, const DrawItem& draw, MeshGrid grid,
                  std::span<const VertexWeight> weights, std::span<Vec2> out);

namespace eval {
struct WeightTable;
}

// Weights for every (node, sprite) a clip deforms, computed once for one discretization step and
// one resolution/skin setting, at the first frame that node draws that sprite (§10, keyed per
// node rather than per sprite so that it never depends on playback history). A handle on the
// clip's shared ClipData: the weights are computed by the first DeformWeights (or draw-data
// builder) of the same clip, looks and step, and shared by all of them.
class HRT_API DeformWeights {
 public:
  DeformWeights(const ClipPose& configured, int32_t step);
  DeformWeights(const DeformWeights&);
  DeformWeights& operator=(const DeformWeights&);
  ~DeformWeights();
  int32_t step() const;
  // Weights of a draw of the pose this was built from (same clip and settings); empty when the
  // draw is not deformed.
  std::span<const VertexWeight> weightsFor(const ClipPose& pose, const DrawItem& draw) const;

 private:
  std::shared_ptr<const eval::WeightTable> table_;
};

}  // namespace hrt
