// Internal fast path of the draw-data builder, exposed for its tests: bone matrices computed once
// per bone and frame, then linear blend skinning of grid vertices with them. The results are
// bit-identical to hrt::skinVertices (same operations in the same order), which recomputes a
// bone's matrices for every vertex.
#pragma once

#include <span>

#include "hrt/deform.hpp"
#include "hrt/evaluate.hpp"

namespace hrt::render {

// out[i] = boneMatrices(pose.bones()[i]) for i < min(out.size(), pose.bones().size()).
void poseBoneMatrices(const ClipPose& pose, std::span<BoneMatrices> out);

// out[i] = (w1·M1 + w2·M2)·rest[i] with M from `bones` (indexed like ClipPose::bones()); a vertex
// without influences (bone[0] == kNoIndex, or i ≥ weights.size()) keeps its rest position.
// rest and out have the same size and may be the same span.
void skinGrid(std::span<const BoneMatrices> bones, std::span<const VertexWeight> weights,
              std::span<const Vec2> rest, std::span<Vec2> out);

}  // namespace hrt::render
