#include "render/skin_plans.hpp"

#include <algorithm>

#include "eval/grid_axes.hpp"
#include "model/clip_data_cache.hpp"
#include "render/sprite_uv.hpp"

namespace hrt::render {

bool fillPlan(SkinPlan& plan, const Project& pr, Index sprite, Index sheet, std::span<const VertexWeight> weights,
              int32_t step, size_t boneCount, std::vector<uint32_t>& slotOf) {
  plan.cols = plan.rows = 0;
  plan.slots.clear();
  plan.runs.clear();
  for (auto& idx : plan.rowIndices) idx.clear();
  if (sprite >= pr.sprites.size() || sheet >= pr.sheets.size()) return false;
  const Sprite& s = pr.sprites[sprite];
  const MeshGrid grid = meshGrid(s.w, s.h, step);
  if (grid.cols < 2 || grid.rows < 2) return false;
  const auto cols = static_cast<uint32_t>(grid.cols), rows = static_cast<uint32_t>(grid.rows);
  const size_t count = size_t{cols} * rows;
  if (weights.size() != count) return false;
  for (const VertexWeight& vw : weights) {
    for (int k = 0; k < 2; ++k) {
      if (vw.bone[k] != kNoIndex && (vw.bone[k] >= boneCount || static_cast<int>(vw.region[k]) > 2)) return false;
    }
  }

  plan.sprite = sprite;
  plan.sheet = sheet;
  plan.texture = pr.textureOf(sheet, sprite);
  // gridVertices' grid, so that D · (gx, gy) is its rest position bit for bit.
  const int xs = grid.cols - 1, ys = grid.rows - 1;
  plan.gx.resize(cols);
  plan.gy.resize(rows);
  for (int c = 0; c < grid.cols; ++c) plan.gx[static_cast<size_t>(c)] = eval::gridX(s.w, c, xs);
  for (int r = 0; r < grid.rows; ++r) plan.gy[static_cast<size_t>(r)] = eval::gridY(s.h, r, ys);

  // The UVs of appendGrid.
  double sheetW, sheetH;
  sheetSize(pr.sheets[plan.texture], sheetW, sheetH);
  const UvRect uv = uvRect(s, sheetW, sheetH);
  plan.u.resize(cols);
  plan.v.resize(rows);
  for (uint32_t c = 0; c < cols; ++c) plan.u[c] = gridU(uv, c, cols);
  for (uint32_t r = 0; r < rows; ++r) plan.v[r] = gridV(uv, r, rows);

  for (int f = 0; f < 2; ++f) {
    const bool flip = f == 1;
    std::vector<uint32_t>& idx = plan.rowIndices[f];
    for (uint32_t c = 0; c + 1 < cols; ++c) {
      const uint32_t tl = c, tr = tl + 1, bl = tl + cols, br = bl + 1;
      idx.insert(idx.end(), {tl, flip ? br : bl, flip ? bl : br, tl, flip ? tr : br, flip ? br : tr});
    }
  }

  // Influences → local slots and runs. Global slot 3 · bone + region, the last one the rest slot.
  const size_t restGlobal = 3 * boneCount;
  slotOf.assign(restGlobal + 1, kRestSlot);
  auto slot = [&](size_t global) -> uint32_t {
    if (slotOf[global] == kRestSlot) {
      slotOf[global] = static_cast<uint32_t>(plan.slots.size());
      plan.slots.push_back(global == restGlobal ? kRestSlot : static_cast<uint32_t>(global));
    }
    return slotOf[global];
  };
  auto globalOf = [](const VertexWeight& vw, int k) { return 3 * size_t{vw.bone[k]} + static_cast<size_t>(vw.region[k]); };
  plan.w0.assign(count, 0);
  plan.w1.assign(count, 0);
  for (uint32_t r = 0; r < rows; ++r) {
    for (uint32_t c = 0; c < cols; ++c) {
      const size_t i = size_t{r} * cols + c;
      const VertexWeight& vw = weights[i];
      uint32_t s0, s1;
      bool blend = false;
      if (vw.bone[0] == kNoIndex) {
        s0 = s1 = slot(restGlobal);
      } else if (vw.bone[1] == kNoIndex && vw.weight[0] == 1.0f) {
        s0 = s1 = slot(globalOf(vw, 0));
      } else {
        blend = true;
        s0 = slot(globalOf(vw, 0));
        s1 = vw.bone[1] == kNoIndex ? s0 : slot(globalOf(vw, 1));
        plan.w0[i] = vw.weight[0];
        plan.w1[i] = vw.bone[1] == kNoIndex ? 0.0 : double{vw.weight[1]};
      }
      SkinRun* last = plan.runs.empty() ? nullptr : &plan.runs.back();
      if (c > 0 && last && last->blend == blend && last->slot0 == s0 && last->slot1 == s1) {
        ++last->count;
      } else {
        plan.runs.push_back(SkinRun{static_cast<uint32_t>(i), 1, r, s0, s1, blend});
      }
    }
  }
  plan.cols = cols;
  plan.rows = rows;
  return true;
}

namespace {

// Vertices, indices and draws of a frame at most: each node that can be drawn, with the largest
// grid among the sprites its exposures show.
void frameBounds(const ClipPose& pose, int32_t step, DrawPlans& plans) {
  const Project& pr = pose.project();
  for (Index i = 0; i < pose.nodes().size(); ++i) {
    const Range drawing = pose.nodeDrawing(i);
    const Index sheet = pose.sheetOfPlay(pose.playOfPose(i));
    if (drawing.count == 0 || sheet == kNoIndex || pr.nodes[pose.skeletonNodeOf(i)].inMatte) continue;
    size_t vertices = 0, indices = 0;
    for (Index e = drawing.first; e < drawing.end(); ++e) {
      const Range keys = pr.sheets[sheet].spriteOfKey;
      const Index key = pr.exposures[e].spriteKey;
      const Index sprite = key < keys.count ? pr.spriteSlots[keys.first + key] : kNoIndex;
      if (sprite == kNoIndex) continue;
      const MeshGrid g = pose.isDeformed(i) ? meshGrid(pr.sprites[sprite].w, pr.sprites[sprite].h, step) : MeshGrid{};
      vertices = std::max(vertices, size_t(g.cols) * size_t(g.rows));
      if (pose.isDeformed(i)) plans.gridBound = std::max(plans.gridBound, vertices);
      indices = std::max(indices, 6 * size_t(g.cols - 1) * size_t(g.rows - 1));
    }
    plans.vertexBound += vertices;
    plans.indexBound += indices;
    plans.drawBound += vertices > 0;
  }
}

}  // namespace

std::shared_ptr<const DrawPlans> sharedDrawPlans(const ClipPose& configured, int32_t step) {
  const eval::PoseLooks looks = eval::poseLooks(configured);
  const auto stepBits = static_cast<uint32_t>(step);
  return configured.project().clipData.get().get<DrawPlans>(
      ClipPart::DrawPlans, configured.clip(), {std::span(&stepBits, 1), looks.sheets, looks.skins}, [&] {
        auto plans = std::make_shared<DrawPlans>();
        plans->weights = eval::sharedWeights(configured, step);
        const eval::WeightTable& table = *plans->weights;
        plans->skin.resize(table.entries.size());
        std::vector<uint32_t> slotOf;
        for (Index e = 0; e < table.entries.size(); ++e) {
          SkinPlan& plan = plans->skin[e];
          fillPlan(plan, configured.project(), table.entries[e].sprite, table.entries[e].sheet, table.weightsOf(e),
                   step, configured.bones().size(), slotOf);
          plans->maxSlots = std::max(plans->maxSlots, plan.slots.size());
        }
        frameBounds(configured, step, *plans);
        return plans;
      });
}

}  // namespace hrt::render
