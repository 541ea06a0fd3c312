#include "hrt/deform.hpp"

#include <algorithm>
#include <map>

#include "model/affine.hpp"
#include "eval/clip_pose_state.hpp"
#include "eval/grid_axes.hpp"
#include "eval/skin_blend.hpp"
#include "eval/weight_table.hpp"
#include "model/clip_data_cache.hpp"

namespace hrt {

using namespace eval;
using namespace model;

MeshGrid meshGrid(int32_t w, int32_t h, int32_t step) {
  step = std::max(step, 1);
  int64_t xs, ys;
  if (w > h) {
    xs = h > 0 ? int64_t{step} * w / h : step;
    ys = step;
  } else {
    xs = step;
    ys = w > 0 ? int64_t{step} * h / w : step;
  }
  xs = std::clamp<int64_t>(xs, 1, 4096);
  ys = std::clamp<int64_t>(ys, 1, 4096);
  return {static_cast<int32_t>(xs + 1), static_cast<int32_t>(ys + 1)};
}

BoneMatrices boneMatrices(const BonePose& bone) {
  BoneMatrices m;
  const Affine rsInv = inverse(bone.restStart);
  m.pre = multiply(bone.deformStart, rsInv);
  Affine stretch = bone.deformStart;
  if (bone.restLength != 0) scale(stretch, bone.deformLength / bone.restLength, 1);
  m.mid = multiply(stretch, rsInv);
  m.post = multiply(bone.deformEnd, inverse(bone.restEnd));
  return m;
}

namespace {

size_t gridCount(MeshGrid grid) {
  return grid.cols > 0 && grid.rows > 0 ? size_t(grid.cols) * size_t(grid.rows) : 0;
}

// Calls f(i, vertex) for the first n vertices of the grid, row-major (gridVertices' order).
template <class F>
void forGridVertices(const DrawItem& draw, const Sprite& sprite, MeshGrid grid, size_t n, F&& f) {
  const int xs = grid.cols - 1, ys = grid.rows - 1;
  size_t i = 0;
  for (int r = 0; r < grid.rows && i < n; ++r) {
    const double y = gridY(sprite.h, r, ys);
    for (int c = 0; c < grid.cols && i < n; ++c, ++i) {
      Vec2 v;
      apply(draw.matrix, gridX(sprite.w, c, xs), y, v.x, v.y);
      f(i, v);
    }
  }
}

}  // namespace

void gridVertices(const DrawItem& draw, const Sprite& sprite, MeshGrid grid, std::span<Vec2> out) {
  forGridVertices(draw, sprite, grid, std::min(out.size(), gridCount(grid)), [&](size_t i, Vec2 v) { out[i] = v; });
}

namespace {

struct Influence {
  double distSq, w;
  BoneRegion region;
};

Influence influence(const BonePose& bone, const Vec2& v) {
  const double sx = bone.restStart.tx, sy = bone.restStart.ty;
  const double ex = bone.restEnd.tx, ey = bone.restEnd.ty;
  const double ax = v.x - sx, ay = v.y - sy, bx = ex - sx, by = ey - sy;
  const double bb = bx * bx + by * by;
  const double t = ax * bx + ay * by;
  if (bb == 0) return {ax * ax + ay * ay, 0, BoneRegion::Pre};   // a zero-length bone
  if (t <= 0) return {ax * ax + ay * ay, t * t / bb, BoneRegion::Pre};
  if (t >= bb) {
    const double px = v.x - ex, py = v.y - ey;
    const double d = px * bx + py * by;
    return {px * px + py * py, d * d / bb, BoneRegion::Post};
  }
  const double cross = ax * by - ay * bx;
  return {cross * cross / bb, cross * cross / bb, BoneRegion::Mid};
}

// Blends the vertex's own bone with a neighbour; when both weights vanish the own bone takes all.
void blend(VertexWeight& out, Index own, BoneRegion ownRegion, double w, Index other,
           BoneRegion otherRegion, double wOther) {
  out.bone[0] = own;
  out.region[0] = ownRegion;
  const double sum = w + wOther;
  if (!(sum > 0)) {
    out.weight[0] = 1;
    return;
  }
  out.weight[0] = static_cast<float>(wOther / sum);
  out.bone[1] = other;
  out.region[1] = otherRegion;
  out.weight[1] = static_cast<float>(w / sum);
}

}  // namespace

void computeWeights(const ClipPose& pose, const DrawItem& draw, MeshGrid grid, std::span<VertexWeight> out) {
  const Project& pr = pose.project();
  const auto bones = pose.bones();
  const size_t n = std::min(out.size(), gridCount(grid));
  const auto all = pose.boneIndices();
  if (draw.sprite >= pr.sprites.size() || draw.bones.first > all.size() || draw.bones.count > all.size() - draw.bones.first) {
    for (size_t i = 0; i < n; ++i) out[i] = VertexWeight{};   // not a draw of this pose: no influences
    return;
  }
  const auto list = all.subspan(draw.bones.first, draw.bones.count);
  forGridVertices(draw, pr.sprites[draw.sprite], grid, n, [&](size_t i, Vec2 vertex) {
    VertexWeight& vw = out[i];
    vw = VertexWeight{};
    if (list.empty()) return;
    Index best = list[0];
    Influence bi = influence(bones[best], vertex);
    for (Index b : list.subspan(1)) {
      Influence inf = influence(bones[b], vertex);
      if (inf.distSq < bi.distSq) {
        best = b;
        bi = inf;
      }
    }
    if (bi.region == BoneRegion::Mid) {
      vw.bone[0] = best;
      vw.region[0] = BoneRegion::Mid;
      vw.weight[0] = 1;
    } else if (bi.region == BoneRegion::Pre) {
      const Index parent = bones[best].parentBone;
      if (parent != kNoIndex && std::find(list.begin(), list.end(), parent) != list.end()) {
        const Influence pi = influence(bones[parent], vertex);
        blend(vw, best, BoneRegion::Pre, bi.w, parent, pi.region, pi.w);
      } else {
        vw.bone[0] = best;
        vw.region[0] = BoneRegion::Pre;
        vw.weight[0] = 1;
      }
    } else {
      Index child = kNoIndex;
      Influence ci{};
      for (Index b : list) {
        if (bones[b].parentBone != best) continue;
        Influence inf = influence(bones[b], vertex);
        if (child == kNoIndex || inf.distSq < ci.distSq) {
          child = b;
          ci = inf;
        }
      }
      if (child != kNoIndex) {
        blend(vw, best, BoneRegion::Post, bi.w, child, ci.region, ci.w);
      } else {
        vw.bone[0] = best;
        vw.region[0] = BoneRegion::Post;
        vw.weight[0] = 1;
      }
    }
  });
}

void skinVertices(const ClipPose& pose, const DrawItem& draw, MeshGrid grid,
                  std::span<const VertexWeight> weights, std::span<Vec2> out) {
  const Project& pr = pose.project();
  if (draw.sprite >= pr.sprites.size()) return;
  gridVertices(draw, pr.sprites[draw.sprite], grid, out);
  const auto bones = pose.bones();
  const size_t n = std::min({out.size(), weights.size(), gridCount(grid)});
  for (size_t i = 0; i < n; ++i) {
    const VertexWeight& vw = weights[i];
    if (vw.bone[0] == kNoIndex) continue;
    if (vw.bone[0] >= bones.size() || (vw.bone[1] != kNoIndex && vw.bone[1] >= bones.size())) continue;   // at rest
    BoneMatrices scratch;
    const Affine m = blendedMatrix(vw, [&](Index b) -> const BoneMatrices& {
      return scratch = boneMatrices(bones[b]);   // recomputed per vertex: see NOTES.md
    });
    const Vec2 v = out[i];
    apply(m, v.x, v.y, out[i].x, out[i].y);
  }
}

namespace eval {

namespace {

std::shared_ptr<const WeightTable> buildWeights(const ClipPose& configured, int32_t step) {
  auto table = std::make_shared<WeightTable>();
  table->step = step;
  const Project& pr = configured.project();
  ClipPose scratch = configured;
  // Every (node, sprite key) a deformed node shows, grouped by the frame its weights come from.
  std::map<float, std::vector<std::pair<Index, Index>>> byFrame;
  const auto nodes = configured.nodes();
  for (Index i = 0; i < nodes.size(); ++i) {
    const Range r = configured.nodeDrawing(i);
    if (r.count == 0 || !configured.isDeformed(i)) continue;
    for (uint32_t k = 0; k < r.count; ++k) {
      const Exposure& e = pr.exposures[r.first + k];
      auto& list = byFrame[e.weightFrame];
      std::pair<Index, Index> item{i, e.spriteKey};
      if (std::find(list.begin(), list.end(), item) == list.end()) list.push_back(item);
    }
  }
  for (const auto& [frame, items] : byFrame) {
    scratch.evaluate(frame);
    for (const auto& [poseIndex, spriteKey] : items) {
      if (table->entryOf.count(WeightTable::key(poseIndex, spriteKey))) continue;
      for (const DrawItem& d : scratch.draws()) {
        if (d.poseIndex != poseIndex) continue;
        if (pr.exposures[scratch.nodes()[poseIndex].exposure].spriteKey != spriteKey) break;
        const MeshGrid grid = meshGrid(pr.sprites[d.sprite].w, pr.sprites[d.sprite].h, step);
        Range range{static_cast<Index>(table->weights.size()), static_cast<uint32_t>(grid.cols * grid.rows)};
        table->weights.resize(table->weights.size() + range.count);
        computeWeights(scratch, d, grid, std::span(table->weights).subspan(range.first, range.count));
        table->entryOf.emplace(WeightTable::key(poseIndex, spriteKey), static_cast<Index>(table->entries.size()));
        table->entries.push_back({range, d.sprite, d.sheet});
        break;
      }
    }
  }
  return table;
}

}  // namespace

PoseLooks poseLooks(const ClipPose& pose) {
  const auto& s = PoseAccess::state(pose);
  // Skin ids as their bits: the key only compares them.
  return {s.sheetOfPlay_, {reinterpret_cast<const uint32_t*>(s.skinOfGroup_.data()), s.skinOfGroup_.size()}};
}

std::shared_ptr<const WeightTable> sharedWeights(const ClipPose& configured, int32_t step) {
  const PoseLooks looks = poseLooks(configured);
  const auto stepBits = static_cast<uint32_t>(step);
  return configured.project().clipData.get().get<WeightTable>(
      ClipPart::Weights, configured.clip(), {std::span(&stepBits, 1), looks.sheets, looks.skins},
      [&] { return buildWeights(configured, step); });
}

Index WeightTable::find(const ClipPose& pose, const DrawItem& draw) const {
  if (draw.bones.count == 0) return kNoIndex;
  const Index exposure = pose.nodes()[draw.poseIndex].exposure;
  if (exposure == kNoIndex) return kNoIndex;
  auto it = entryOf.find(key(draw.poseIndex, pose.project().exposures[exposure].spriteKey));
  return it == entryOf.end() ? kNoIndex : it->second;
}

}  // namespace eval

DeformWeights::DeformWeights(const ClipPose& configured, int32_t step) : table_(sharedWeights(configured, step)) {}
DeformWeights::DeformWeights(const DeformWeights&) = default;
DeformWeights& DeformWeights::operator=(const DeformWeights&) = default;
DeformWeights::~DeformWeights() = default;

int32_t DeformWeights::step() const { return table_->step; }

std::span<const VertexWeight> DeformWeights::weightsFor(const ClipPose& pose, const DrawItem& draw) const {
  const Index entry = table_->find(pose, draw);
  return entry == kNoIndex ? std::span<const VertexWeight>() : table_->weightsOf(entry);
}

}  // namespace hrt
