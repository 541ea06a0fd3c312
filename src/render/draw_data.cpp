// The draw-data builder (reference §8, §10, §11, §12): an evaluated frame as batches of textured
// triangles, deformed drawings from their shared skin plans, and what a GPU needs to skin them.
// Quads and meshes are in mesh_append.cpp, skin plans in skin_plans.cpp, the SIMD loops in
// skin_kernels.cpp.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>

#include <limits>

#include "model/affine.hpp"
#include "eval/skin_blend.hpp"
#include "hrt/render.hpp"
#include "render/mesh_append.hpp"
#include "render/skin_kernels.hpp"
#include "render/skin_plans.hpp"

namespace hrt {

namespace {

void poseBoneMatrices(const ClipPose& pose, std::span<BoneMatrices> out) {
  const auto bones = pose.bones();
  const size_t n = std::min(out.size(), bones.size());
  for (size_t i = 0; i < n; ++i) out[i] = boneMatrices(bones[i]);
}

}  // namespace

using render::appendQuad;
using render::DrawOrigin;
using render::DrawWriter;
using render::fitsIndices;
using render::kRestSlot;
using render::MatteMap;
using render::offsetRows;
using render::SkinPlan;
using render::skinRuns;
using render::validSprite;
using render::vertexColor;

struct DrawDataBuilder::Impl {
  Impl(const ClipPose& configured, const DrawSettings& s)
      : settings(s), skin(render::sharedDrawPlans(configured, std::clamp(s.step, kMinMeshStep, kMaxMeshStep))),
        clipBones(configured.bones().size()) {
    reserveScratch();
  }

  // Scratch for the clip's largest deformed draw from the start, so any builder can build any
  // instance at any frame without allocating: a crowd's threads take instances as they come free.
  void reserveScratch() {
    const size_t grid = skin->gridBound, slots = 3 * clipBones + 1;
    scratchWeights.resize(std::max(scratchWeights.size(), grid));
    scratchVertices.resize(std::max(scratchVertices.size(), grid));
    scratchBones.resize(std::max(scratchBones.size(), clipBones));
    scratchSlots.resize(std::max(scratchSlots.size(), clipBones));
    scratchSlotMatrices.resize(std::max(scratchSlotMatrices.size(), skin->maxSlots));
    scratchSlotOf.reserve(slots);
    render::SkinPlan& p = scratchPlan;
    for (auto* v : {&p.gx, &p.gy, &p.w0, &p.w1}) v->reserve(grid);
    for (auto* v : {&p.u, &p.v}) v->reserve(grid);
    for (auto& idx : p.rowIndices) idx.reserve(6 * grid);
    p.slots.reserve(slots);
    p.runs.reserve(grid);
  }

  void appendPlanned(const Project& project, const SkinPlan& plan, const DrawItem& d, const MatteMap& matte,
                     std::span<const Vec2> rest, const DrawOrigin& origin, DrawData& out);
  // Draw data that has never held a frame of this clip gets room for its largest at once.
  void reserve(DrawData& out) const {
    if (out.cursor.vertices != 0 || out.positions.capacity() >= skin->vertexBound) return;
    out.positions.reserve(skin->vertexBound);
    out.matteCoords.reserve(skin->vertexBound);
    out.colors.reserve(skin->vertexBound);
    out.uvs.reserve(skin->vertexBound);
    out.indices.reserve(skin->indexBound);
    out.batches.reserve(skin->drawBound);
    out.items.reserve(skin->drawBound);
    out.keys.reserve(skin->drawBound);
  }
  void appendDraws(const ClipPose& pose, size_t firstDraw, size_t drawCount, Index prop, DrawData& out);

  DrawSettings settings;
  std::shared_ptr<const render::DrawPlans> skin;   // the clip's, for these looks and step
  std::vector<VertexWeight> scratchWeights;       // a drawing's weights at the current frame
  render::SkinPlan scratchPlan;                    // and its plan (fillPlan)
  std::vector<uint32_t> scratchSlotOf;
  std::vector<Vec2> scratchVertices;               // a drawing's rest positions
  std::vector<BoneMatrices> scratchBones;          // per bone of the pose, computed once per frame
  std::vector<uint32_t> scratchSlots;              // per bone of the pose: its place in a draw's bone list
  std::vector<Affine> scratchSlotMatrices;         // per frame and draw: region matrix · draw matrix
  size_t clipBones = 0;                            // ClipPose::bones() of the clip, fixed per clip
};

// A copied vector holds its elements only, not the reserved room: reserve it again.
DrawDataBuilder::DrawDataBuilder(const DrawDataBuilder& other) : impl_(std::make_unique<Impl>(*other.impl_)) {
  impl_->reserveScratch();
}

DrawDataBuilder& DrawDataBuilder::operator=(const DrawDataBuilder& other) {
  if (this != &other) {
    impl_ = std::make_unique<Impl>(*other.impl_);
    impl_->reserveScratch();
  }
  return *this;
}

DrawDataBuilder::DrawDataBuilder(DrawDataBuilder&&) noexcept = default;
DrawDataBuilder& DrawDataBuilder::operator=(DrawDataBuilder&&) noexcept = default;
DrawDataBuilder::~DrawDataBuilder() = default;

const DrawSettings& DrawDataBuilder::settings() const { return impl_->settings; }

size_t DrawDataBuilder::scratchBytes() const {
  auto bytes = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  const Impl& m = *impl_;
  const render::SkinPlan& p = m.scratchPlan;
  const size_t plan = bytes(p.gx) + bytes(p.gy) + bytes(p.u) + bytes(p.v) + bytes(p.rowIndices[0]) +
                      bytes(p.rowIndices[1]) + bytes(p.slots) + bytes(p.runs) + bytes(p.w0) + bytes(p.w1);
  return sizeof(*this) + sizeof(Impl) + bytes(m.scratchWeights) + plan + bytes(m.scratchSlotOf) +
         bytes(m.scratchVertices) + bytes(m.scratchBones) + bytes(m.scratchSlots) + bytes(m.scratchSlotMatrices);
}

// A deformed drawing from its plan: the plan's UVs and indices, with only the positions (and a
// masked drawing's matte UVs, from its `rest` positions) computed. Position = Σ wₖ · (Mₖ · D) · (gx, gy):
// skinVertices' Σ wₖ · Mₖ · (D · (gx, gy)) regrouped, within rounding of it.
void DrawDataBuilder::Impl::appendPlanned(const Project& project, const SkinPlan& plan, const DrawItem& d,
                                          const MatteMap& matte, std::span<const Vec2> rest, const DrawOrigin& origin,
                                          DrawData& out) {
  const uint32_t cols = plan.cols, rows = plan.rows;
  const size_t count = size_t{cols} * rows;
  const std::vector<uint32_t>& row0 = plan.rowIndices[0];
  if (!fitsIndices(out, count, row0.size() * (rows - 1))) return;   // nothing drawn, as appendSpriteMesh
  const Affine& D = d.matrix;
  // Orientation of the unskinned grid, as appendSpriteMesh computes it.
  Vec2 tl, tr, bl;
  model::apply(D, plan.gx[0], plan.gy[0], tl.x, tl.y);
  model::apply(D, plan.gx[cols - 1], plan.gy[0], tr.x, tr.y);
  model::apply(D, plan.gx[0], plan.gy[rows - 1], bl.x, bl.y);
  const bool flip = (tr.x - tl.x) * (bl.y - tl.y) - (tr.y - tl.y) * (bl.x - tl.x) > 0;
  const VertexColor color = vertexColor(settings.tint, d.opacity);
  const std::vector<uint32_t>& row = plan.rowIndices[flip ? 1 : 0];
  const size_t perRow = row.size();
  const DrawKey key{origin.node, origin.poseIndex, origin.prop, plan.texture, d.sprite, matte.sheet,
                    matte.mode == MaskMode::None ? kNoIndex : d.matteSprite, render::packedColor(color), cols, rows,
                    flip, static_cast<uint8_t>(matte.mode), 1, 0, 0, 0};
  DrawWriter w(out, project, key, matte.rect, static_cast<uint32_t>(perRow * (rows - 1)), origin);

  const size_t nSlots = plan.slots.size();
  Affine* n = scratchSlotMatrices.data();
  for (size_t k = 0; k < nSlots; ++k) {
    const uint32_t g = plan.slots[k];
    if (g == kRestSlot) {
      n[k] = D;
    } else {
      n[k] = model::multiply(eval::regionMatrix(scratchBones[g / 3], static_cast<BoneRegion>(g % 3)), D);
    }
  }
  skinRuns(plan.runs.data(), plan.runs.size(), n, plan.gx.data(), plan.gy.data(), plan.w0.data(), plan.w1.data(),
           cols, w.positions());
  if (matte.mode != MaskMode::None) {
    MatteCoord* m = w.matteCoords();
    for (size_t i = 0; i < count; ++i) matte.uv(rest[i], m[i].mu, m[i].mv);
  }
  if (w.rewrite()) {
    VertexUv* vx = w.uvs();
    for (uint32_t r = 0; r < rows; ++r) {
      for (uint32_t c = 0; c < cols; ++c, ++vx) *vx = {plan.u[c], plan.v[r]};
    }
    // Triangles: the first row's, moved down one row of vertices at a time.
    offsetRows(row.data(), perRow, rows - 1, w.base(), cols, w.indices());
  }
  w.finish();
}

DrawDataBuilder::DrawDataBuilder(const ClipPose& configured, const DrawSettings& settings)
    : impl_(std::make_unique<Impl>(configured, settings)) {}

void DrawDataBuilder::build(const ClipPose& pose, DrawData& out) {
  out.beginFrame();
  impl_->reserve(out);
  impl_->appendDraws(pose, 0, pose.draws().size(), kNoIndex, out);
  out.endFrame();
}

void DrawDataBuilder::append(const ClipPose& pose, size_t firstDraw, size_t drawCount, DrawData& out, Index prop) {
  impl_->reserve(out);
  impl_->appendDraws(pose, firstDraw, drawCount, prop, out);
}

void DrawDataBuilder::Impl::appendDraws(const ClipPose& pose, size_t firstDraw, size_t drawCount, Index prop,
                                        DrawData& out) {
  const Project& pr = pose.project();
  const auto draws = pose.draws();
  const size_t boneCount = pose.bones().size();
  bool bonesReady = false;
  const size_t endDraw = std::min(draws.size(), firstDraw + drawCount);
  for (size_t di = firstDraw; di < endDraw; ++di) {
    const DrawItem& d = draws[di];
    if (!validSprite(pr, d.sheet, d.sprite)) continue;
    const MaskSpec mask{d.mask, d.matteSprite, d.matteMatrix};
    const DrawOrigin origin{d.node, d.poseIndex, prop, true};
    if (d.bones.count == 0) {
      appendQuad(pr, d.sheet, d.sprite, d.matrix, d.opacity, settings.tint, mask, origin, out);
      continue;
    }

    // A deformed drawing (§10): the tessellated quad, skinned with the bones' matrices of this frame.
    if (!bonesReady) {
      if (scratchBones.size() < boneCount) scratchBones.resize(boneCount);
      poseBoneMatrices(pose, std::span(scratchBones).first(boneCount));
      bonesReady = true;
    }
    const Sprite& s = pr.sprites[d.sprite];
    const eval::WeightTable& table = *skin->weights;
    const MeshGrid grid = meshGrid(s.w, s.h, table.step);
    const size_t count = size_t(grid.cols) * size_t(grid.rows);
    const Index entry = table.find(pose, d);
    std::span<const VertexWeight> weights = entry == kNoIndex ? std::span<const VertexWeight>() : table.weightsOf(entry);
    const SkinPlan* plan = nullptr;
    if (weights.size() != count) {   // not met at its weight frame (another skin): weigh it now
      if (scratchWeights.size() < count) scratchWeights.resize(count);
      const std::span<VertexWeight> w = std::span(scratchWeights).first(count);
      computeWeights(pose, d, grid, w);
      weights = w;
    } else {
      const SkinPlan& p = skin->skin[entry];
      if (p.cols > 0 && p.sprite == d.sprite && p.sheet == d.sheet) plan = &p;
    }
    if (!plan) {   // weighed now, or the table's weights on another sprite of the same grid
      if (!render::fillPlan(scratchPlan, pr, d.sprite, d.sheet, weights, table.step, boneCount, scratchSlotOf)) continue;
      plan = &scratchPlan;
    }
    const MatteMap matte = render::matteMap(pr, d.sheet, mask);
    if (matte.hidden) continue;
    if (scratchVertices.size() < count) scratchVertices.resize(std::max(count, skin->gridBound));
    const std::span<Vec2> rest = std::span(scratchVertices).first(count);
    if (matte.mode != MaskMode::None || settings.gpuSkinning) gridVertices(d, s, grid, rest);
    if (scratchSlotMatrices.size() < plan->slots.size()) {
      scratchSlotMatrices.resize(std::max(plan->slots.size(), skin->maxSlots));
    }
    const size_t firstVertex = out.cursor.vertices;
    appendPlanned(pr, *plan, d, matte, rest, origin, out);
    if (!settings.gpuSkinning || out.cursor.vertices == firstVertex) continue;

    // What a GPU needs to skin the same vertices: slot 0 identity, bone k of the draw's list at
    // 1 + 3k + region (pre, mid, post), two influences and the rest position per vertex.
    const auto list = pose.boneIndices().subspan(d.bones.first, d.bones.count);
    // VertexInfluence slots are 16-bit: a draw whose 1 + 3 × bones matrices do not fit has no
    // SkinnedDraw (its vertices above are skinned already), rather than slots that wrap around.
    if (1 + 3 * list.size() > kMaxSkinSlots) continue;
    if (scratchSlots.size() < boneCount) scratchSlots.resize(boneCount);
    SkinnedDraw sd{};
    sd.draw = static_cast<Index>(di);
    sd.firstVertex = static_cast<uint32_t>(firstVertex);
    sd.vertexCount = static_cast<uint32_t>(count);
    sd.firstMatrix = static_cast<uint32_t>(out.boneMatrices.size());
    sd.matrixCount = static_cast<uint32_t>(1 + 3 * list.size());
    sd.firstInfluence = static_cast<uint32_t>(out.influences.size());
    out.skinned.push_back(sd);
    out.boneMatrices.push_back(Affine{});
    for (size_t k = 0; k < list.size(); ++k) {
      const BoneMatrices& m = scratchBones[list[k]];
      out.boneMatrices.push_back(m.pre);
      out.boneMatrices.push_back(m.mid);
      out.boneMatrices.push_back(m.post);
      scratchSlots[list[k]] = static_cast<uint32_t>(1 + 3 * k);
    }
    for (size_t i = 0; i < count; ++i) {
      const VertexWeight& vw = weights[i];
      VertexInfluence inf{};
      inf.slot[0] = inf.slot[1] = 0;
      inf.weight[0] = inf.weight[1] = 0;
      if (vw.bone[0] == kNoIndex) {
        inf.weight[0] = 1;   // kept at its rest position: the identity
      } else {
        for (int k = 0; k < 2; ++k) {
          if (vw.bone[k] == kNoIndex || vw.bone[k] >= boneCount) continue;
          inf.slot[k] = static_cast<uint16_t>(scratchSlots[vw.bone[k]] + static_cast<uint32_t>(vw.region[k]));
          inf.weight[k] = vw.weight[k];
        }
      }
      inf.restX = static_cast<float>(rest[i].x);
      inf.restY = static_cast<float>(rest[i].y);
      out.influences.push_back(inf);
    }
  }
}

}  // namespace hrt
