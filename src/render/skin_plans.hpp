// What does not change from frame to frame in a deformed drawing (reference §10 caches the weights
// per sprite the same way): the sprite-space grid, UVs, triangle indices and the weights grouped in
// runs of vertices sharing their bones. One plan per entry of the clip's weight table, made with it
// and shared, as part of the clip's ClipData, by every draw-data builder of the same looks and step.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "eval/weight_table.hpp"
#include "hrt/render.hpp"

namespace hrt::render {

// A local slot standing for the draw's own matrix (a vertex no bone influences stays at rest).
inline constexpr uint32_t kRestSlot = std::numeric_limits<uint32_t>::max();

// Consecutive vertices of one grid row skinned by the same one or two region matrices.
struct SkinRun {
  uint32_t first;      // vertex index (row · cols + first column)
  uint32_t count;
  uint32_t row;
  uint32_t slot0, slot1;   // into SkinPlan::slots
  bool blend;          // two weights per vertex (SkinPlan::w0 / w1), else weight 1 on slot0
};

struct SkinPlan {
  Index sprite = kNoIndex, sheet = kNoIndex;
  Index texture = kNoIndex;                // the sheet or page holding the sprite (Project::textureOf)
  uint32_t cols = 0, rows = 0;             // 0: no plan (a degenerate grid, or weights that do not fit it)
  std::vector<double> gx, gy;              // sprite-space grid: x per column, y per row (gridVertices)
  std::vector<float> u, v;                 // texture coordinates per column / row (appendGrid's)
  std::vector<uint32_t> rowIndices[2];     // the triangles of the first row of cells; [1] mirrored
  std::vector<uint32_t> slots;             // 3 · bone + region, or kRestSlot
  std::vector<SkinRun> runs;
  std::vector<double> w0, w1;              // per vertex, used by blend runs
};

// The render part of a clip's ClipData for one look and step.
struct DrawPlans {
  std::shared_ptr<const eval::WeightTable> weights;
  std::vector<SkinPlan> skin;              // per weight entry
  size_t maxSlots = 0;                     // the most slots of any skin plan
  // At most what one frame draws (every drawable node showing its largest sprite grid): a new
  // instance's draw data is reserved to it once rather than grown draw by draw on its first frame.
  size_t vertexBound = 0, indexBound = 0, drawBound = 0;
  size_t gridBound = 0;                    // vertices of the largest deformed grid
};

// The plans for `configured`'s looks at `step`, from the Project's ClipData (built on first use).
std::shared_ptr<const DrawPlans> sharedDrawPlans(const ClipPose& configured, int32_t step);

// Makes `plan` the plan of `sprite` of `sheet` skinned with `weights` (one per vertex of its grid at
// `step`, bones below `boneCount`), reusing the plan's storage: the builder plans a drawing met with
// other weights than its weight frame's (another skin) this way, frame by frame, without allocating
// after warm-up. `slotOf` is scratch, grown to 3 · boneCount + 1 entries. Returns false, and leaves
// plan.cols 0, when the grid is degenerate or the weights do not fit it.
bool fillPlan(SkinPlan& plan, const Project& project, Index sprite, Index sheet, std::span<const VertexWeight> weights,
              int32_t step, size_t boneCount, std::vector<uint32_t>& slotOf);

}  // namespace hrt::render
