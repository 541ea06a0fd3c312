// Evaluation of one clip at one frame (reference §4, §5, §7, §9, §10, §11).
#include <algorithm>
#include <cmath>

#include "eval/catmull.hpp"
#include "eval/channel_table.hpp"
#include "eval/clip_plan.hpp"
#include "eval/clip_pose_state.hpp"
#include "eval/curve_segments.hpp"
#include "eval/node_channels.hpp"
#include "model/affine.hpp"
#include "model/resolution_error.hpp"
#include "hrt/evaluate.hpp"

namespace hrt {

ClipPose::State::State(const Project& project, Index clip)
    : project_(&project), clip_(clip), plan_(eval::sharedClipPlan(project, clip)) {
  const Clip& c = project.clips[clip];
  const eval::ClipPlan& plan = *plan_;
  skinOfGroup_.assign(c.groups.count, kAllSkins);
  sheetOfPlay_.reserve(c.plays.count);
  for (Index p = 0; p < c.plays.count; ++p) {
    const Binding& b = project.bindings[project.plays[c.plays.first + p].binding];
    sheetOfPlay_.push_back(b.sheetGroup == kNoIndex ? kNoIndex : project.chooseSheet(b.sheetGroup, ""));
  }
  nodes_.resize(plan.info.size());
  // Only the animated ones until the first crossfade (evaluateNodes).
  pivot_.resize(plan.animatedPivotSlots);
  rest_.resize(plan.animatedRestSlots);
  restEnd_.resize(plan.matteSlots);
  deformEnd_.resize(plan.matteSlots);
  segments_.resize(plan.groups.size());
  curveValues_.resize(plan.curves.size());
  bones_ = plan.bones;
  draws_.resize(plan.candidates);
  drawOrder_.resize(plan.candidates);
}

ClipPose::ClipPose(const Project& project, Index clip) : s_(std::make_unique<State>(project, clip)) {}
ClipPose::ClipPose(const ClipPose& other) : s_(std::make_unique<State>(*other.s_)) {}
ClipPose& ClipPose::operator=(const ClipPose& other) {
  if (this != &other) s_ = std::make_unique<State>(*other.s_);
  return *this;
}
ClipPose::ClipPose(ClipPose&&) noexcept = default;
ClipPose& ClipPose::operator=(ClipPose&&) noexcept = default;
ClipPose::~ClipPose() = default;

const Project& ClipPose::project() const { return *s_->project_; }
Index ClipPose::clip() const { return s_->clip_; }
double ClipPose::frame() const { return s_->frame_; }
void ClipPose::setRootTransform(const Affine& root) { s_->root_ = root; }
std::span<const NodePose> ClipPose::nodes() const { return s_->nodes_; }
Index ClipPose::sheetOfPlay(Index play) const { return s_->sheetOfPlay_[play]; }
std::span<const DrawItem> ClipPose::draws() const { return std::span(s_->draws_.data(), s_->drawCount_); }
std::span<const BonePose> ClipPose::bones() const { return s_->bones_; }
Index ClipPose::playOfPose(Index poseIndex) const { return s_->plan_->info[poseIndex].play; }
Index ClipPose::playNodeOffset(Index play) const { return s_->plan_->playNodeOffset[play]; }
std::span<const Index> ClipPose::boneIndices() const { return s_->plan_->boneList; }
Index ClipPose::skeletonNodeOf(Index poseIndex) const { return s_->plan_->info[poseIndex].skeletonNode; }
Range ClipPose::nodeDrawing(Index poseIndex) const { return s_->plan_->info[poseIndex].drawing; }
bool ClipPose::isDeformed(Index poseIndex) const { return s_->plan_->info[poseIndex].bones.count > 0; }
int32_t ClipPose::skinOfGroup(Index clipGroup) const {
  return clipGroup < s_->skinOfGroup_.size() ? s_->skinOfGroup_[clipGroup] : kAllSkins;
}

size_t ClipPose::instanceBytes() const {
  auto bytes = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  const State& s = *s_;
  return sizeof(*this) + sizeof(State) + bytes(s.sheetOfPlay_) + bytes(s.skinOfGroup_) + bytes(s.nodes_) +
         bytes(s.pivot_) + bytes(s.rest_) + bytes(s.restEnd_) + bytes(s.deformEnd_) + bytes(s.segments_) +
         bytes(s.curveValues_) + bytes(s.draws_) + bytes(s.drawOrder_) + bytes(s.bones_);
}

Status ClipPose::setResolution(std::string_view resolution) {
  const Project& pr = *s_->project_;
  std::vector<Index>& sheetOfPlay_ = s_->sheetOfPlay_;
  const Index clip_ = s_->clip_;
  if (!pr.hasResolution(resolution)) return unknownResolution(pr, resolution);
  const Clip& c = pr.clips[clip_];
  for (Index p = 0; p < c.plays.count; ++p) {
    const Binding& b = pr.bindings[pr.plays[c.plays.first + p].binding];
    sheetOfPlay_[p] = b.sheetGroup == kNoIndex ? kNoIndex : pr.chooseSheet(b.sheetGroup, resolution);
  }
  return {};
}

void ClipPose::setSkin(Index clipGroup, int32_t skinId) {
  if (clipGroup < s_->skinOfGroup_.size()) s_->skinOfGroup_[clipGroup] = skinId;
}

Index ClipPose::State::exposureAt(Index poseIndex, float frame) const {
  const Project& pr = *project_;
  const eval::PlanNodeInfo& info = plan_->info[poseIndex];
  const int32_t skin = info.group == kNoIndex ? kAllSkins : skinOfGroup_[info.group];
  const Exposure* e = pr.exposures.data() + info.drawing.first;
  auto shows = [&](uint32_t k) {
    return (skin == kAllSkins || e[k].skinId < 0 || e[k].skinId == skin) && frame >= e[k].frame &&
           frame < e[k].frame + e[k].repeat;
  };
  if (info.disjointExposures) {
    // At most one exposure covers the frame, so the first that does is the only one: try the one
    // shown last frame, else the last one starting at or before the frame.
    const Index previous = nodes_[poseIndex].exposure;
    if (previous != kNoIndex && previous - info.drawing.first < info.drawing.count &&
        shows(previous - info.drawing.first)) {
      return previous;
    }
    uint32_t lo = 0, hi = info.drawing.count;   // first k with e[k].frame > frame
    while (lo < hi) {
      const uint32_t mid = (lo + hi) / 2;
      if (e[mid].frame <= frame) {
        lo = mid + 1;
      } else {
        hi = mid;
      }
    }
    return lo > 0 && shows(lo - 1) ? info.drawing.first + lo - 1 : kNoIndex;
  }
  for (uint32_t k = 0; k < info.drawing.count; ++k) {
    if (shows(k)) return info.drawing.first + k;
  }
  return kNoIndex;
}

void ClipPose::evaluate(double frame) {
  s_->evaluateNodes(frame, nullptr, 0, 1);
  s_->buildDrawList();
}

bool ClipPose::canBlendWith(const ClipPose& other) const {
  const State& s = *s_;
  const State& o = *other.s_;
  if (o.project_ != s.project_ || o.plan_->playNodeOffset != s.plan_->playNodeOffset) return false;
  const Project& pr = *s.project_;
  const Clip& a = pr.clips[s.clip_];
  const Clip& b = pr.clips[o.clip_];
  for (Index p = 0; p < a.plays.count; ++p) {
    const Binding& x = pr.bindings[pr.plays[a.plays.first + p].binding];
    const Binding& y = pr.bindings[pr.plays[b.plays.first + p].binding];
    if (x.skeleton != y.skeleton || x.sheetGroup != y.sheetGroup) return false;
  }
  return true;
}

void ClipPose::evaluateBlended(double frame, const ClipPose& from, double fromFrame, double weight) {
  s_->evaluateNodes(frame, from.s_.get(), fromFrame, std::clamp(weight, 0.0, 1.0));
  s_->buildDrawList();
}

// Every timing group located once, then every animated curve's value (reference §3).
void ClipPose::State::evaluateCurves(float frame) {
  const Project& pr = *project_;
  const eval::ClipPlan& plan = *plan_;
  for (size_t g = 0; g < plan.groups.size(); ++g) {
    const eval::TimingGroup& t = plan.groups[g];
    switch (t.kind) {
      case CurveKind::Bezier:
        eval::locateBezier(pr.bezierPoints.data() + t.firstPoint, t.count, t.sorted, frame, segments_[g]);
        break;
      case CurveKind::Linear:
        eval::locateLinear(pr.linearPoints.data() + t.firstPoint, t.count, t.sorted, frame, segments_[g]);
        break;
      case CurveKind::Catmull:
      case CurveKind::Pivot:
        break;   // 3D curves have no timing group (eval::PlanCurve is a float curve)
    }
  }
  for (size_t c = 0; c < plan.curves.size(); ++c) {
    const eval::PlanCurve& pc = plan.curves[c];
    const eval::SegmentState& seg = segments_[pc.group];
    switch (pc.kind) {
      case CurveKind::Bezier:
        curveValues_[c] = eval::bezierValue(pr.bezierPoints.data() + pc.firstPoint, pc.count, seg);
        break;
      case CurveKind::Linear:
        curveValues_[c] = eval::linearValue(pr.linearPoints.data() + pc.firstPoint, pc.count, seg, frame);
        break;
      case CurveKind::Catmull:
      case CurveKind::Pivot:
        break;   // likewise never planned
    }
  }
}

void ClipPose::State::evaluateNodes(double frame, const State* from, double fromFrame, double weight) {
  using namespace eval;
  using namespace model;
  const Project& pr = *project_;
  const ClipPlan& plan = *plan_;
  frame_ = frame;
  if (from && (pivot_.size() < plan.pivotSlots || rest_.size() < plan.restSlots)) {
    // Blended, every rest value and pivot may differ from the plan's: they all get a slot (once).
    pivot_.resize(plan.pivotSlots);
    rest_.resize(plan.restSlots);
  }
  blended_ = from != nullptr;
  const auto fframe = static_cast<float>(frame);
  const bool fromDrawings = from && weight < 0.5;
  if (!from) evaluateCurves(fframe);
  const size_t n = plan.info.size();
  NodeValues v;
  for (size_t i = 0; i < n; ++i) {
    const PlanNodeInfo& info = plan.info[i];
    const PlanNode& pn = plan.nodes[i];
    const NodeValues* values = &pn.base;
    Affine local;
    double localZ = 0;
    CosSin deformRotation{pn.deformCos, pn.deformSin};
    if (!from && pn.constant) {
      local = pn.local;
      localZ = pn.localZ;
    } else {
      bool hasTransform = info.hasTransform;
      if (from) {
        // Same skeletons in the same plays (canBlendWith): pose indices correspond one to one.
        const ChannelSet* set = info.channelSet == kNoIndex ? nullptr : &pr.channelSets[info.channelSet];
        const Index fs = from->plan_->info[i].channelSet;
        const ChannelSet* fromSet = fs == kNoIndex ? nullptr : &pr.channelSets[fs];
        v = blendNodeValues(evaluateNodeValues(pr, fromSet, fromFrame), evaluateNodeValues(pr, set, frame), weight);
        hasTransform = hasTransform || (fromSet && fromSet->hasTransform);
      } else {
        v = pn.base;
        for (uint32_t k = 0; k < pn.sourceCount; ++k) {
          const ValueSource& src = plan.sources[pn.firstSource + k];
          switch (src.kind) {
            case ValueSource::Kind::Float:
              v.*src.slot = curveValues_[src.curve];
              break;
            case ValueSource::Kind::Path: {
              Vec3 p;
              const double* distances =
                  src.distances == kNoIndex ? nullptr : plan.catmullDistances.data() + src.distances;
              if (src.hasVelocity) {
                const double fraction =
                    src.velocityCurve == kNoIndex ? src.velocityConstant : curveValues_[src.velocityCurve];
                p = evaluateCatmull(pr, src.curve, frame, &fraction, distances);
              } else if (distances) {
                p = evaluateCatmull(pr, src.curve, frame, nullptr, distances);
              } else {
                p = evaluateCurve3(pr, src.curve, frame);
              }
              v.x = p.x;
              v.y = p.y;
              v.z = p.z;
              break;
            }
            case ValueSource::Kind::Pivot: {
              const Vec3 p = evaluateCurve3(pr, src.curve, frame);
              v.pivotX = p.x;
              v.pivotY = p.y;
              v.pivotZ = p.z;
              break;
            }
          }
        }
      }
      values = &v;
      local = nodeLocal(v, hasTransform, info.hasDeform, localZ, deformRotation, from ? nullptr : &pn.trig);
      if (info.hasDeform) {
        for (Index a = info.parent; a != kNoIndex && plan.info[a].hasDeform; a = plan.info[a].parent) {
          const PlanNode& an = plan.nodes[a];
          if (!from && an.restConstant) {
            local = multiply(multiply(an.pa, local), an.paInverse);
          } else {
            const RestValues& r = rest_[an.restSlot];
            const Affine pa = restFrame(r.x, r.y, r.rotation, r.length);
            local = multiply(multiply(pa, local), inverse(pa));
          }
        }
      }
    }
    const NodeValues& val = *values;
    if (pn.restSlot < rest_.size()) rest_[pn.restSlot] = {val.restX, val.restY, val.restLength, val.restRotation};
    if (pn.pivotSlot < pivot_.size()) pivot_[pn.pivotSlot] = {val.pivotX, val.pivotY, val.pivotZ};
    NodePose& pose = nodes_[i];
    if (info.parent == kNoIndex) {
      pose.world = multiply(root_, local);
      pose.z = localZ;
    } else {
      pose.world = multiply(nodes_[info.parent].world, local);
      pose.z = nodes_[info.parent].z + localZ;
    }
    pose.opacity = static_cast<float>(val.opacity);
    // exposureAt reads the last frame's exposure as a hint before it is replaced.
    pose.exposure = fromDrawings ? from->exposureAt(static_cast<Index>(i), static_cast<float>(fromFrame))
                    : info.drawing.count > 0 ? exposureAt(static_cast<Index>(i), fframe)
                                             : kNoIndex;
    pose.sprite = kNoIndex;
    const Index sheet = sheetOfPlay_[info.play];
    if (pose.exposure != kNoIndex && sheet != kNoIndex) {
      pose.sprite = pr.spriteSlots[pr.sheets[sheet].spriteOfKey.first + pr.exposures[pose.exposure].spriteKey];
    }

    if (info.deformMatte) {
      // Rest and deform frames of deformation matte nodes (reference §10).
      const bool parentInMatte = info.parent != kNoIndex && plan.info[info.parent].deformMatte;
      const Affine parentModel = info.parent == kNoIndex ? root_ : nodes_[info.parent].world;
      // A bone's end frames are in its BonePose, other matte nodes' in restEnd_ and deformEnd_.
      const Index parentBone = parentInMatte ? plan.boneOfPose[info.parent] : kNoIndex;
      const Index parentSlot = parentInMatte ? plan.nodes[info.parent].matteSlot : kNoIndex;
      const Affine& parentRestEnd = !parentInMatte            ? parentModel
                                    : parentBone != kNoIndex ? bones_[parentBone].restEnd
                                                              : restEnd_[parentSlot];
      const Affine& parentDeformEnd = !parentInMatte            ? parentModel
                                      : parentBone != kNoIndex ? bones_[parentBone].deformEnd
                                                                : deformEnd_[parentSlot];
      Affine rs = parentRestEnd;
      translate(rs, val.restX, val.restY);
      if (val.restRotation != 0) {
        if (!from && pn.restConstant) {
          rotateCosSin(rs, pn.restCos, pn.restSin);
        } else {
          rotate(rs, val.restRotation);
        }
      }
      Affine re = rs;
      translate(re, val.restLength, 0);
      Affine ds = pose.world, de = pose.world;
      if (info.hasDeform) {
        ds = parentDeformEnd;
        translate(ds, val.deformX, val.deformY);
        if (val.deformRotation != 0) rotateCosSin(ds, deformRotation.c, deformRotation.s);
        de = ds;
        translate(de, val.deformLength, 0);
      }
      const Index bone = plan.boneOfPose[i];
      if (bone == kNoIndex) {
        restEnd_[pn.matteSlot] = re;
        deformEnd_[pn.matteSlot] = de;
      } else {
        BonePose& b = bones_[bone];
        b.restStart = rs;
        b.restEnd = re;
        b.deformStart = ds;
        b.deformEnd = de;
        b.restLength = val.restLength;
        b.deformLength = val.deformLength;
      }
    }
  }
}

void ClipPose::State::buildDrawList() {
  using namespace model;
  const Project& pr = *project_;
  const eval::ClipPlan& plan = *plan_;
  // Draw list: per play by world z, then larger pre-order index first; plays in reverse order.
  drawCount_ = 0;
  const Clip& c = pr.clips[clip_];
  for (Index p = c.plays.count; p-- > 0;) {
    const size_t first = drawCount_;
    // Collected from the last node back, so that equal z (the common case) is already in order and
    // insertion sort does little; the order is total, so the result is the one any sort gives.
    for (Index i = plan.playNodeOffset[p + 1]; i-- > plan.playNodeOffset[p];) {
      if (plan.info[i].candidate && nodes_[i].sprite != kNoIndex) drawOrder_[drawCount_++] = i;
    }
    auto before = [&](Index a, Index b) {
      if (nodes_[a].z != nodes_[b].z) return nodes_[a].z < nodes_[b].z;
      return a > b;
    };
    for (size_t k = first + 1; k < drawCount_; ++k) {
      const Index x = drawOrder_[k];
      size_t j = k;
      for (; j > first && before(x, drawOrder_[j - 1]); --j) drawOrder_[j] = drawOrder_[j - 1];
      drawOrder_[j] = x;
    }
  }
  size_t out = 0;
  for (size_t k = 0; k < drawCount_; ++k) {
    const Index i = drawOrder_[k];
    const eval::PlanNodeInfo& info = plan.info[i];
    const NodePose& pose = nodes_[i];
    DrawItem& d = draws_[out];
    d.play = info.play;
    d.node = info.skeletonNode;
    d.poseIndex = i;
    d.sheet = sheetOfPlay_[info.play];
    d.sprite = pose.sprite;
    d.matrix = multiply(pose.world, pr.sprites[pose.sprite].local);
    d.z = pose.z;
    d.opacity = pose.opacity;
    d.mask = MaskMode::None;
    d.matteNode = kNoIndex;
    d.matteSprite = kNoIndex;
    d.matteMatrix = Affine{};
    d.bones = info.bones;
    if (info.mask != MaskMode::None) {
      const NodePose& matte = nodes_[info.matte];
      if (matte.sprite != kNoIndex) {
        d.mask = info.mask;
        d.matteNode = plan.info[info.matte].skeletonNode;
        d.matteSprite = matte.sprite;
        d.matteMatrix = multiply(matte.world, pr.sprites[matte.sprite].local);
      } else if (info.mask == MaskMode::InverseCutter) {
        continue;   // nothing to show through: an inverse cutter without matte hides everything
      }
    }
    ++out;
  }
  drawCount_ = out;
}

Locator ClipPose::locatorOf(Index poseIndex) const {
  const State& s = *s_;
  const auto& nodes_ = s.nodes_;
  const auto& plan_ = s.plan_;
  const auto& pivot_ = s.pivot_;
  const bool blended_ = s.blended_;
  Locator l;
  if (poseIndex >= nodes_.size()) return l;
  Affine m = nodes_[poseIndex].world;
  // The pivot: this frame's when animated or blended, else the plan's constant one.
  const eval::PlanNode& pn = plan_->nodes[poseIndex];
  const Index slot = pn.pivotSlot;
  const Vec3 p = slot == kNoIndex                                           ? Vec3{}
                 : slot < pivot_.size() && (blended_ || pn.pivotAnimated) ? pivot_[slot]
                                                                          : Vec3{pn.base.pivotX, pn.base.pivotY, pn.base.pivotZ};
  model::translate(m, p.x, p.y);
  l.x = m.tx;
  l.y = m.ty;
  l.z = nodes_[poseIndex].z + p.z;
  l.scaleX = std::hypot(m.a, m.b);
  l.scaleY = std::hypot(m.c, m.d);
  l.rotationDegrees = std::atan2(m.b, m.a) * 180.0 / model::kPi;
  l.valid = l.scaleX > 0 && l.scaleY > 0;
  return l;
}

Index ClipPose::findNode(std::string_view name, bool includeMattes) const {
  const auto& plan_ = s_->plan_;
  const Project* project_ = s_->project_;
  for (Index i = 0; i < plan_->info.size(); ++i) {
    const SkeletonNode& n = project_->nodes[plan_->info[i].skeletonNode];
    if (!includeMattes && n.inMatte) continue;
    if (project_->str(n.name) == name) return i;
  }
  return kNoIndex;
}

Locator ClipPose::locator(std::string_view nodeName) const { return locatorOf(findNode(nodeName, false)); }

double ClipPose::channelValue(Index poseIndex, Channel channel) const {
  const auto& plan_ = s_->plan_;
  const Project* project_ = s_->project_;
  const double frame_ = s_->frame_;
  if (static_cast<int>(channel) >= kChannelCount) return 0;   // not a channel
  const eval::PlanNodeInfo& info = plan_->info[poseIndex];
  const double fallback = eval::channelRule(channel).fallback;
  if (info.channelSet == kNoIndex) return fallback;
  return eval::channelValue(*project_, project_->channelSets[info.channelSet], channel, frame_, fallback);
}

}  // namespace hrt
