#include "eval/clip_plan.hpp"

#include <cmath>
#include <map>

#include "eval/catmull.hpp"
#include "eval/channel_table.hpp"
#include "eval/curve_segments.hpp"
#include "model/affine.hpp"
#include "model/clip_data_cache.hpp"
#include "model/float_bits.hpp"

namespace hrt::eval {

namespace {

constexpr double kZQuantum = 1.0 / 65536.0;

bool isCutter(NodeKind k) { return k == NodeKind::Cutter || k == NodeKind::InverseCutter; }

// Builds the node table, the bones and the masks (reference §10, §11).
class PlanBuilder {
 public:
  PlanBuilder(const Project& project, Index clip, ClipPlan& plan) : pr_(project), clip_(clip), plan_(plan) {}

  void build() {
    buildNodes();
    buildBonesAndMasks();
    for (Index i = 0; i < plan_.info.size(); ++i) buildValues(i);
    numberSlots();
  }

 private:
  void buildNodes() {
    const Clip& c = pr_.clips[clip_];
    for (Index p = 0; p < c.plays.count; ++p) {
      const Play& play = pr_.plays[c.plays.first + p];
      const Binding& b = pr_.bindings[play.binding];
      const Skeleton& sk = pr_.skeletons[b.skeleton];
      const auto offset = static_cast<Index>(plan_.info.size());
      plan_.playNodeOffset.push_back(offset);
      for (uint32_t j = 0; j < sk.nodes.count; ++j) {
        const SkeletonNode& n = pr_.nodes[sk.nodes.first + j];
        PlanNodeInfo info{};
        info.skeletonNode = sk.nodes.first + j;
        info.parent = n.parent == kNoIndex ? kNoIndex : offset + (n.parent - sk.nodes.first);
        info.channelSet = pr_.nodeChannelSets[b.channelSetOfNode + j];
        info.drawing = pr_.nodeDrawings[b.drawingOfNode + j];
        const Index g = pr_.nodeGroups[play.groupOfNode + j];
        info.group = g == kNoIndex ? kNoIndex : g - c.groups.first;
        info.play = p;
        info.mask = MaskMode::None;
        info.matte = kNoIndex;
        info.candidate = info.drawing.count > 0 && !n.inMatte ? 1 : 0;
        info.deformMatte = n.inMatte && pr_.nodes[n.effectOwner].kind == NodeKind::Deform ? 1 : 0;
        const ChannelSet* set = info.channelSet == kNoIndex ? nullptr : &pr_.channelSets[info.channelSet];
        info.hasDeform = set && set->hasDeform ? 1 : 0;
        info.hasTransform = set && set->hasTransform ? 1 : 0;
        info.disjointExposures = disjoint(pr_.exposures.data() + info.drawing.first, info.drawing.count) ? 1 : 0;
        plan_.info.push_back(info);
        plan_.candidates += info.candidate;
      }
    }
    plan_.playNodeOffset.push_back(static_cast<Index>(plan_.info.size()));
    plan_.boneOfPose.assign(plan_.info.size(), kNoIndex);
    plan_.nodes.resize(plan_.info.size());
  }

  // Sorted by start and each ending (in float, as the lookup computes it) before the next starts.
  static bool disjoint(const Exposure* e, uint32_t n) {
    for (uint32_t k = 0; k < n; ++k) {
      if (!(e[k].repeat >= 0)) return false;
      if (k + 1 < n && !(e[k].frame + e[k].repeat <= e[k + 1].frame)) return false;
    }
    return true;
  }

  // Effects apply to everything beneath the effect node: a node's effects are its own and those of
  // its ancestors. Bones are numbered in discovery order, plays in order.
  void buildBonesAndMasks() {
    auto& info = plan_.info;
    for (Index p = 0; p + 1 < plan_.playNodeOffset.size(); ++p) {
      const Index offset = plan_.playNodeOffset[p];
      const Play& play = pr_.plays[pr_.clips[clip_].plays.first + p];
      const Index base = pr_.skeletons[pr_.bindings[play.binding].skeleton].nodes.first;
      for (Index i = offset; i < plan_.playNodeOffset[p + 1]; ++i) {
        if (!info[i].candidate) continue;
        uint32_t cutterEntries = 0;
        Index entry = kNoIndex;
        MaskMode mode = MaskMode::None;
        const auto bonesFirst = static_cast<Index>(plan_.boneList.size());
        for (Index a = i; a != kNoIndex; a = info[a].parent) {
          const SkeletonNode& effect = pr_.nodes[info[a].skeletonNode];
          if (effect.matte == kNoIndex) continue;
          const Index matteFirst = offset + (effect.matte - base);
          const Index matteEnd = offset + (pr_.nodes[effect.matte].subtreeEnd - base);
          if (isCutter(effect.kind)) {
            for (Index m = matteFirst; m < matteEnd; ++m) {
              if (info[m].drawing.count == 0) continue;
              ++cutterEntries;
              entry = m;
              mode = effect.kind == NodeKind::Cutter ? MaskMode::Cutter : MaskMode::InverseCutter;
            }
          } else if (effect.kind == NodeKind::Deform) {
            for (Index m = matteFirst; m < matteEnd; ++m) {
              if (!info[m].hasDeform) continue;
              if (plan_.boneOfPose[m] == kNoIndex) {
                BonePose bone{};
                bone.play = p;
                bone.node = info[m].skeletonNode;
                for (Index up = info[m].parent; up != kNoIndex && up >= matteFirst; up = info[up].parent) {
                  if (plan_.boneOfPose[up] != kNoIndex) {
                    bone.parentBone = plan_.boneOfPose[up];
                    break;
                  }
                }
                plan_.boneOfPose[m] = static_cast<Index>(plan_.bones.size());
                plan_.bones.push_back(bone);
              }
              plan_.boneList.push_back(plan_.boneOfPose[m]);
            }
          }
        }
        info[i].bones = {bonesFirst, static_cast<uint32_t>(plan_.boneList.size() - bonesFirst)};
        // Toon Boom's runtime honours one cutter entry at most (MAX_ACTIVE_EFFECTS = 1): a drawing
        // cut by two matte drawings is drawn unmasked.
        if (cutterEntries == 1) {
          info[i].mask = mode;
          info[i].matte = entry;
        }
      }
    }
  }

  // The PlanCurve of an animated float curve; curves keyed alike share a TimingGroup.
  Index planCurve(Index curve) {
    auto it = curveIndex_.find(curve);
    if (it != curveIndex_.end()) return it->second;
    const Curve& c = pr_.curves[curve];
    std::vector<float> key{static_cast<float>(c.kind)};
    bool sorted = false;
    switch (c.kind) {
      case CurveKind::Bezier: {
        const BezierPoint* pts = pr_.bezierPoints.data() + c.points.first;
        for (uint32_t k = 0; k < c.points.count; ++k) {
          key.insert(key.end(), {pts[k].x, pts[k].lx, pts[k].rx, static_cast<float>(pts[k].constSeg)});
        }
        sorted = keysSorted(pts, c.points.count);
        break;
      }
      case CurveKind::Linear: {
        const LinearPoint* pts = pr_.linearPoints.data() + c.points.first;
        for (uint32_t k = 0; k < c.points.count; ++k) key.push_back(pts[k].x);
        sorted = keysSorted(pts, c.points.count);
        break;
      }
      case CurveKind::Catmull:
      case CurveKind::Pivot:
        break;   // 3D curves are never float sources (floatSource)
    }
    // Keyed by bits: NaN keys group with themselves, −0 apart from +0 (the search sees no difference
    // there, but nothing is gained by merging them).
    std::vector<uint32_t> bits(key.size());
    for (size_t k = 0; k < key.size(); ++k) bits[k] = floatBits(key[k]);
    auto [g, added] = groupIndex_.emplace(bits, static_cast<Index>(plan_.groups.size()));
    if (added) plan_.groups.push_back({c.kind, static_cast<uint8_t>(sorted), c.points.first, c.points.count});
    const auto index = static_cast<Index>(plan_.curves.size());
    plan_.curves.push_back({g->second, c.kind, c.points.first, c.points.count});
    curveIndex_.emplace(curve, index);
    return index;
  }

  // True when a pivot curve gives the same point at every frame (`value`): evaluatePivot picks
  // one of its points, so equal points (bit for bit) make it constant.
  bool constantPivot(Index curve, Vec3& value) const {
    const Curve& c = pr_.curves[curve];
    if (c.kind != CurveKind::Pivot) return false;
    if (c.points.count == 0) {
      value = {};
      return true;
    }
    const PivotPoint* pts = pr_.pivotPoints.data() + c.points.first;
    auto same = [](float a, float b) { return floatBits(a) == floatBits(b); };
    for (uint32_t k = 1; k < c.points.count; ++k) {
      if (!same(pts[k].x, pts[0].x) || !same(pts[k].y, pts[0].y) || !same(pts[k].z, pts[0].z)) return false;
    }
    value = {pts[0].x, pts[0].y, pts[0].z};
    return true;
  }

  struct Source {
    bool animated = false;
    double constant = 0;
    Index curve = kNoIndex;   // PlanCurve
  };

  // A float channel as eval::channelValue reads it: absent → fallback, constant, a 3D curve → the
  // fallback, an empty curve → 0, one point → that value, else animated.
  Source floatSource(const ChannelSet& s, Channel c, double fallback) {
    if (!s.has(c)) return {false, fallback};
    const ChannelRef& ref = pr_.channelRefs[s.ref(c)];
    if (ref.curve == kNoIndex) return {false, ref.constant};
    if (isCurve3(pr_, ref)) return {false, fallback};
    const Curve& curve = pr_.curves[ref.curve];
    if (curve.points.count == 0) return {false, 0.0};
    if (curve.points.count == 1) return {false, evaluateCurve(pr_, ref.curve, 1)};
    return {true, 0, planCurve(ref.curve)};
  }

  // A float channel's value into each of its fields: folded into `v` when constant, else a source.
  void floatValue(const ChannelSet& s, const ChannelRule& r, NodeValues& v,
                  std::vector<double NodeValues::*>& animatedSlots) {
    const Source src = floatSource(s, r.channel, r.fallback);
    for (auto slot : r.fields) {
      if (!slot) continue;
      if (!src.animated) {
        v.*slot = src.constant;
        continue;
      }
      ValueSource vs;
      vs.slot = slot;
      vs.curve = src.curve;
      plan_.sources.push_back(vs);
      animatedSlots.push_back(slot);
    }
  }

  // A 3D path (always animated), with its velocity channel when a catmull has one.
  void pathSource(const ChannelSet& s) {
    ValueSource vs;
    vs.kind = ValueSource::Kind::Path;
    vs.curve = pr_.channelRefs[s.ref(Channel::XYZ)].curve;
    if (pr_.curves[vs.curve].kind == CurveKind::Catmull && s.has(Channel::Velocity)) {
      vs.hasVelocity = 1;
      const Source velocity = floatSource(s, Channel::Velocity, channelRule(Channel::Velocity).fallback);
      vs.velocityConstant = velocity.constant;
      vs.velocityCurve = velocity.animated ? velocity.curve : kNoIndex;
    }
    if (pr_.curves[vs.curve].kind == CurveKind::Catmull) {
      vs.distances = static_cast<Index>(plan_.catmullDistances.size());
      appendCatmullDistances(pr_, vs.curve, plan_.catmullDistances);
    }
    plan_.sources.push_back(vs);
  }

  void pivotValue(const ChannelSet& s, const ChannelRule& r, NodeValues& v, PlanNode& node) {
    const Index curve = pr_.channelRefs[s.ref(Channel::Pivot)].curve;
    Vec3 pivot;
    if (constantPivot(curve, pivot)) {
      // A step function through one point (the common case) or through equal points.
      const double xyz[3] = {pivot.x, pivot.y, pivot.z};
      for (int k = 0; k < 3 && r.fields[k]; ++k) v.*r.fields[k] = xyz[k];
    } else {
      ValueSource vs;
      vs.kind = ValueSource::Kind::Pivot;
      vs.curve = curve;
      plan_.sources.push_back(vs);
      node.pivotAnimated = 1;
    }
    node.pivotSlot = 0;   // numbered by numberSlots
  }

  // evaluateNodeValues' rules (the channel table), with every constant folded into `base`.
  void buildValues(Index i) {
    const PlanNodeInfo& info = plan_.info[i];
    PlanNode& node = plan_.nodes[i];
    node.firstSource = static_cast<uint32_t>(plan_.sources.size());
    std::vector<double NodeValues::*> animatedSlots;
    if (info.channelSet != kNoIndex) {
      const ChannelSet& s = pr_.channelSets[info.channelSet];
      NodeValues& v = node.base;
      forEachRule(
          pr_, s, [&](const ChannelRule& r) { floatValue(s, r, v, animatedSlots); }, [&](const ChannelRule&) { pathSource(s); },
          [&](const ChannelRule& r) { pivotValue(s, r, v, node); });
    }
    node.sourceCount = static_cast<uint32_t>(plan_.sources.size()) - node.firstSource;
    if (info.hasDeform) node.restSlot = 0;   // numbered by numberSlots
    if (info.deformMatte && plan_.boneOfPose[i] == kNoIndex) node.matteSlot = plan_.matteSlots++;
    const NodeValues& v = node.base;
    auto animated = [&](double NodeValues::*slot) {
      for (auto a : animatedSlots) {
        if (a == slot) return true;
      }
      return false;
    };
    const bool restAnimated = animated(&NodeValues::restX) || animated(&NodeValues::restY) ||
                              animated(&NodeValues::restLength) || animated(&NodeValues::restRotation);
    node.restConstant = restAnimated ? 0 : 1;
    LocalTrig& trig = node.trig;
    if (!animated(&NodeValues::rotation)) {
      trig.rotation = 1;
      trig.rotationCos = std::cos(v.rotation);
      trig.rotationSin = std::sin(v.rotation);
    }
    if (!animated(&NodeValues::skew)) {
      trig.skew = 1;
      const double r = v.skew * model::kPi / 180.0;
      trig.skewSin = std::sin(r);
      trig.skewCos = std::cos(r);
    }
    if (!animated(&NodeValues::deformRotation)) {
      trig.deform = 1;
      trig.deformCos = std::cos(v.deformRotation);
      trig.deformSin = std::sin(v.deformRotation);
    }
    if (!animated(&NodeValues::restRotation)) {
      trig.rest = 1;
      trig.restCos = std::cos(-v.restRotation);
      trig.restSin = std::sin(-v.restRotation);
    }
    if (info.hasDeform && node.restConstant) {
      node.pa = restFrame(v.restX, v.restY, v.restRotation, v.restLength);
      node.paInverse = model::inverse(node.pa);
      node.restCos = std::cos(v.restRotation);
      node.restSin = std::sin(v.restRotation);
    }
    // Constant when nothing it reads moves: its own values and the rest frames it is conjugated by.
    bool constant = node.sourceCount == 0;
    if (info.hasDeform) {
      for (Index a = info.parent; constant && a != kNoIndex && plan_.info[a].hasDeform; a = plan_.info[a].parent) {
        constant = plan_.nodes[a].restConstant != 0;
      }
    }
    node.constant = constant ? 1 : 0;
    if (constant) {
      CosSin deform;
      node.local = nodeLocal(v, info.hasTransform, info.hasDeform, node.localZ, deform);
      node.deformCos = deform.c;
      node.deformSin = deform.s;
      if (info.hasDeform) {
        for (Index a = info.parent; a != kNoIndex && plan_.info[a].hasDeform; a = plan_.info[a].parent) {
          node.local = model::multiply(model::multiply(plan_.nodes[a].pa, node.local), plan_.nodes[a].paInverse);
        }
      }
    }
  }

  // Rest and pivot slots: those of animated values first.
  void numberSlots() {
    for (int pass = 0; pass < 2; ++pass) {
      for (PlanNode& n : plan_.nodes) {
        const bool restAnimated = !n.restConstant;
        if (n.restSlot != kNoIndex && restAnimated == (pass == 0)) n.restSlot = plan_.restSlots++;
        if (n.pivotSlot != kNoIndex && (n.pivotAnimated != 0) == (pass == 0)) n.pivotSlot = plan_.pivotSlots++;
      }
      if (pass == 0) {
        plan_.animatedRestSlots = plan_.restSlots;
        plan_.animatedPivotSlots = plan_.pivotSlots;
      }
    }
  }

  const Project& pr_;
  Index clip_;
  ClipPlan& plan_;
  std::map<Index, Index> curveIndex_;
  std::map<std::vector<uint32_t>, Index> groupIndex_;
};

}  // namespace

Affine restFrame(double x, double y, double rotation, double length) {
  Affine pa;
  model::translate(pa, x, y);
  model::rotate(pa, rotation);
  model::translate(pa, length, 0);
  return pa;
}

Affine nodeLocal(const NodeValues& v, bool hasTransform, bool hasDeform, double& localZ, CosSin& deform,
                 const LocalTrig* trig) {
  using namespace model;
  static const LocalTrig kNone;
  const LocalTrig& t = trig ? *trig : kNone;
  Affine local;
  localZ = 0;
  if (hasTransform) {
    const double qz = std::floor(v.z / kZQuantum + 0.5) * kZQuantum;
    translate(local, v.pivotX + v.x, v.pivotY + v.y);
    if (v.rotation != 0) {
      if (t.rotation) {
        rotateCosSin(local, t.rotationCos, t.rotationSin);
      } else {
        rotate(local, v.rotation);
      }
    }
    if (v.skew != 0) {
      if (t.skew) {
        skewSinCos(local, t.skewSin, t.skewCos);
      } else {
        skew(local, v.skew);
      }
    }
    scale(local, v.scaleX, v.scaleY);
    translate(local, -v.pivotX, -v.pivotY);
    localZ = (v.pivotZ + qz) + -v.pivotZ;
  }
  if (hasDeform) {
    // Maps the bone's rest end frame onto its deformed end frame (reference §4).
    translate(local, v.deformX, v.deformY);
    deform = {};
    if (v.deformRotation != 0) {
      deform = t.deform ? CosSin{t.deformCos, t.deformSin}
                        : CosSin{std::cos(v.deformRotation), std::sin(v.deformRotation)};
      rotateCosSin(local, deform.c, deform.s);
    }
    translate(local, v.deformLength - v.restLength, 0);
    if (v.restRotation != 0) {
      if (t.rest) {
        rotateCosSin(local, t.restCos, t.restSin);
      } else {
        rotate(local, -v.restRotation);
      }
    }
    translate(local, -v.restX, -v.restY);
  }
  return local;
}

std::shared_ptr<const ClipPlan> buildClipPlan(const Project& project, Index clip) {
  auto plan = std::make_shared<ClipPlan>();
  PlanBuilder(project, clip, *plan).build();
  return plan;
}

std::shared_ptr<const ClipPlan> sharedClipPlan(const Project& project, Index clip) {
  return project.clipData.get().get<ClipPlan>(ClipPart::Plan, clip, {}, [&] { return buildClipPlan(project, clip); });
}

}  // namespace hrt::eval
