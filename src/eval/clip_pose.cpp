// Evaluation of one clip at one frame (reference §4, §5, §7, §9, §10, §11).
#include <algorithm>
#include <cmath>

#include "model/affine.hpp"
#include "eval/node_channels.hpp"
#include "hrt/evaluate.hpp"

namespace hrt {

namespace {

constexpr double kZQuantum = 1.0 / 65536.0;

bool isCutter(NodeKind k) { return k == NodeKind::Cutter || k == NodeKind::InverseCutter; }

}  // namespace

ClipPose::ClipPose(const Project& project, Index clip) : project_(&project), clip_(clip) {
  const Clip& c = project.clips[clip];
  skinOfGroup_.assign(c.groups.count, kAllSkins);
  for (Index p = 0; p < c.plays.count; ++p) {
    const Play& play = project.plays[c.plays.first + p];
    const Binding& b = project.bindings[play.binding];
    const Skeleton& sk = project.skeletons[b.skeleton];
    const Index offset = static_cast<Index>(info_.size());
    playNodeOffset_.push_back(offset);
    sheetOfPlay_.push_back(b.sheetGroup == kNoIndex ? kNoIndex : project.chooseSheet(b.sheetGroup, ""));
    for (uint32_t j = 0; j < sk.nodes.count; ++j) {
      const SkeletonNode& n = project.nodes[sk.nodes.first + j];
      NodeInfo info{};
      info.skeletonNode = sk.nodes.first + j;
      info.parent = n.parent == kNoIndex ? kNoIndex : offset + (n.parent - sk.nodes.first);
      info.channelSet = project.nodeChannelSets[b.channelSetOfNode + j];
      info.drawing = project.nodeDrawings[b.drawingOfNode + j];
      const Index g = project.nodeGroups[play.groupOfNode + j];
      info.group = g == kNoIndex ? kNoIndex : g - c.groups.first;
      info.play = p;
      info.mask = MaskMode::None;
      info.matte = kNoIndex;
      info.candidate = info.drawing.count > 0 && !n.inMatte ? 1 : 0;
      info.deformMatte = n.inMatte && project.nodes[n.effectOwner].kind == NodeKind::Deform ? 1 : 0;
      info.hasDeform = info.channelSet != kNoIndex && project.channelSets[info.channelSet].hasDeform ? 1 : 0;
      info_.push_back(info);
    }
  }
  playNodeOffset_.push_back(static_cast<Index>(info_.size()));
  const size_t n = info_.size();
  nodes_.resize(n);
  pivot_.resize(n);
  rest_.resize(n);
  restEnd_.resize(n);
  deformEnd_.resize(n);
  boneOfPose_.assign(n, kNoIndex);
  buildBonesAndMasks();
  size_t candidates = 0;
  for (const auto& i : info_) candidates += i.candidate;
  draws_.resize(candidates);
  drawOrder_.resize(candidates);
}

Index ClipPose::playOfPose(Index poseIndex) const { return info_[poseIndex].play; }

// Effects apply to everything beneath the effect node: a node's effects are its own and those of
// its ancestors (reference §10, §11). Bones are numbered in discovery order, plays in order.
void ClipPose::buildBonesAndMasks() {
  const Project& pr = *project_;
  std::vector<Range> bonesOfNode(info_.size());
  for (Index p = 0; p + 1 < playNodeOffset_.size(); ++p) {
    const Index offset = playNodeOffset_[p];
    const Play& play = pr.plays[pr.clips[clip_].plays.first + p];
    const Index base = pr.skeletons[pr.bindings[play.binding].skeleton].nodes.first;
    for (Index i = offset; i < playNodeOffset_[p + 1]; ++i) {
      NodeInfo& info = info_[i];
      if (!info.candidate) continue;
      uint32_t cutterEntries = 0;
      Index entry = kNoIndex;
      MaskMode mode = MaskMode::None;
      const Index bonesFirst = static_cast<Index>(boneList_.size());
      for (Index a = i; a != kNoIndex; a = info_[a].parent) {
        const SkeletonNode& effect = pr.nodes[info_[a].skeletonNode];
        if (effect.matte == kNoIndex) continue;
        const Index matteFirst = offset + (effect.matte - base);
        const Index matteEnd = offset + (pr.nodes[effect.matte].subtreeEnd - base);
        if (isCutter(effect.kind)) {
          for (Index m = matteFirst; m < matteEnd; ++m) {
            if (info_[m].drawing.count == 0) continue;
            ++cutterEntries;
            entry = m;
            mode = effect.kind == NodeKind::Cutter ? MaskMode::Cutter : MaskMode::InverseCutter;
          }
        } else if (effect.kind == NodeKind::Deform) {
          for (Index m = matteFirst; m < matteEnd; ++m) {
            if (!info_[m].hasDeform) continue;
            if (boneOfPose_[m] == kNoIndex) {
              BonePose bone{};
              bone.play = p;
              bone.node = info_[m].skeletonNode;
              for (Index up = info_[m].parent; up != kNoIndex && up >= matteFirst; up = info_[up].parent) {
                if (boneOfPose_[up] != kNoIndex) {
                  bone.parentBone = boneOfPose_[up];
                  break;
                }
              }
              boneOfPose_[m] = static_cast<Index>(bones_.size());
              bones_.push_back(bone);
            }
            boneList_.push_back(boneOfPose_[m]);
          }
        }
      }
      info.bones = {bonesFirst, static_cast<uint32_t>(boneList_.size() - bonesFirst)};
      // Toon Boom's runtime honours one cutter entry at most (MAX_ACTIVE_EFFECTS = 1): a drawing
      // cut by two matte drawings is drawn unmasked.
      if (cutterEntries == 1) {
        info.mask = mode;
        info.matte = entry;
      }
    }
  }
}

void ClipPose::setResolution(std::string_view resolution) {
  const Project& pr = *project_;
  const Clip& c = pr.clips[clip_];
  for (Index p = 0; p < c.plays.count; ++p) {
    const Binding& b = pr.bindings[pr.plays[c.plays.first + p].binding];
    sheetOfPlay_[p] = b.sheetGroup == kNoIndex ? kNoIndex : pr.chooseSheet(b.sheetGroup, resolution);
  }
}

void ClipPose::setSkin(Index clipGroup, int32_t skinId) {
  if (clipGroup < skinOfGroup_.size()) skinOfGroup_[clipGroup] = skinId;
}

Index ClipPose::exposureAt(const NodeInfo& info, float frame) const {
  const Project& pr = *project_;
  const int32_t skin = info.group == kNoIndex ? kAllSkins : skinOfGroup_[info.group];
  const Exposure* e = pr.exposures.data() + info.drawing.first;
  for (uint32_t k = 0; k < info.drawing.count; ++k) {
    if (skin != kAllSkins && e[k].skinId >= 0 && e[k].skinId != skin) continue;
    if (frame >= e[k].frame && frame < e[k].frame + e[k].repeat) return info.drawing.first + k;
  }
  return kNoIndex;
}

void ClipPose::evaluate(double frame) {
  evaluateNodes(frame, nullptr, 0, 1);
  buildDrawList();
}

bool ClipPose::canBlendWith(const ClipPose& other) const {
  if (other.project_ != project_ || other.playNodeOffset_ != playNodeOffset_) return false;
  const Project& pr = *project_;
  const Clip& a = pr.clips[clip_];
  const Clip& b = pr.clips[other.clip_];
  for (Index p = 0; p < a.plays.count; ++p) {
    const Binding& x = pr.bindings[pr.plays[a.plays.first + p].binding];
    const Binding& y = pr.bindings[pr.plays[b.plays.first + p].binding];
    if (x.skeleton != y.skeleton || x.sheetGroup != y.sheetGroup) return false;
  }
  return true;
}

void ClipPose::evaluateBlended(double frame, const ClipPose& from, double fromFrame, double weight) {
  evaluateNodes(frame, &from, fromFrame, std::clamp(weight, 0.0, 1.0));
  buildDrawList();
}

void ClipPose::evaluateNodes(double frame, const ClipPose* from, double fromFrame, double weight) {
  using namespace eval;
  using namespace model;
  const Project& pr = *project_;
  frame_ = frame;
  const auto fframe = static_cast<float>(frame);
  const bool fromDrawings = from && weight < 0.5;
  const size_t n = info_.size();
  for (size_t i = 0; i < n; ++i) {
    const NodeInfo& info = info_[i];
    const ChannelSet* set = info.channelSet == kNoIndex ? nullptr : &pr.channelSets[info.channelSet];
    NodeValues v = evaluateNodeValues(pr, set, frame);
    bool hasTransform = set && set->hasTransform;
    if (from) {
      // Same skeletons in the same plays (canBlendWith): pose indices correspond one to one.
      const Index fs = from->info_[i].channelSet;
      const ChannelSet* fromSet = fs == kNoIndex ? nullptr : &pr.channelSets[fs];
      v = blendNodeValues(evaluateNodeValues(pr, fromSet, fromFrame), v, weight);
      hasTransform = hasTransform || (fromSet && fromSet->hasTransform);
    }
    Affine local;
    double localZ = 0;
    if (hasTransform) {
      const double qz = std::floor(v.z / kZQuantum + 0.5) * kZQuantum;
      translate(local, v.pivotX + v.x, v.pivotY + v.y);
      rotate(local, v.rotation);
      skew(local, v.skew);
      scale(local, v.scaleX, v.scaleY);
      translate(local, -v.pivotX, -v.pivotY);
      localZ = (v.pivotZ + qz) + -v.pivotZ;
    }
    rest_[i] = {v.restX, v.restY, v.restLength, v.restRotation};
    if (info.hasDeform) {
      // Maps the bone's rest end frame onto its deformed end frame (reference §4).
      translate(local, v.deformX, v.deformY);
      rotate(local, v.deformRotation);
      translate(local, v.deformLength - v.restLength, 0);
      rotate(local, -v.restRotation);
      translate(local, -v.restX, -v.restY);
      for (Index a = info.parent; a != kNoIndex && info_[a].hasDeform; a = info_[a].parent) {
        const RestValues& r = rest_[a];
        Affine pa;
        translate(pa, r.x, r.y);
        rotate(pa, r.rotation);
        translate(pa, r.length, 0);
        local = multiply(multiply(pa, local), inverse(pa));
      }
    }
    NodePose& pose = nodes_[i];
    if (info.parent == kNoIndex) {
      pose.world = multiply(root_, local);
      pose.z = localZ;
    } else {
      pose.world = multiply(nodes_[info.parent].world, local);
      pose.z = nodes_[info.parent].z + localZ;
    }
    pose.opacity = static_cast<float>(v.opacity);
    pivot_[i] = {v.pivotX, v.pivotY, v.pivotZ};
    pose.exposure = fromDrawings ? from->exposureAt(from->info_[i], static_cast<float>(fromFrame))
                                 : exposureAt(info, fframe);
    pose.sprite = kNoIndex;
    const Index sheet = sheetOfPlay_[info.play];
    if (pose.exposure != kNoIndex && sheet != kNoIndex) {
      pose.sprite = pr.spriteSlots[pr.sheets[sheet].spriteOfKey.first + pr.exposures[pose.exposure].spriteKey];
    }

    if (info.deformMatte) {
      // Rest and deform frames of deformation matte nodes (reference §10).
      const bool parentInMatte = info.parent != kNoIndex && info_[info.parent].deformMatte;
      const Affine parentModel = info.parent == kNoIndex ? root_ : nodes_[info.parent].world;
      const Affine& parentRestEnd = parentInMatte ? restEnd_[info.parent] : parentModel;
      const Affine& parentDeformEnd = parentInMatte ? deformEnd_[info.parent] : parentModel;
      Affine rs = parentRestEnd;
      translate(rs, v.restX, v.restY);
      rotate(rs, v.restRotation);
      Affine re = rs;
      translate(re, v.restLength, 0);
      Affine ds = pose.world, de = pose.world;
      if (info.hasDeform) {
        ds = parentDeformEnd;
        translate(ds, v.deformX, v.deformY);
        rotate(ds, v.deformRotation);
        de = ds;
        translate(de, v.deformLength, 0);
      }
      restEnd_[i] = re;
      deformEnd_[i] = de;
      if (boneOfPose_[i] != kNoIndex) {
        BonePose& bone = bones_[boneOfPose_[i]];
        bone.restStart = rs;
        bone.restEnd = re;
        bone.deformStart = ds;
        bone.deformEnd = de;
        bone.restLength = v.restLength;
        bone.deformLength = v.deformLength;
      }
    }
  }
}

void ClipPose::buildDrawList() {
  using namespace model;
  const Project& pr = *project_;
  // Draw list: per play by world z, then larger pre-order index first; plays in reverse order.
  drawCount_ = 0;
  const Clip& c = pr.clips[clip_];
  for (Index p = c.plays.count; p-- > 0;) {
    const size_t first = drawCount_;
    for (Index i = playNodeOffset_[p]; i < playNodeOffset_[p + 1]; ++i) {
      if (info_[i].candidate && nodes_[i].sprite != kNoIndex) drawOrder_[drawCount_++] = i;
    }
    std::sort(drawOrder_.begin() + static_cast<std::ptrdiff_t>(first),
              drawOrder_.begin() + static_cast<std::ptrdiff_t>(drawCount_), [&](Index a, Index b) {
                if (nodes_[a].z != nodes_[b].z) return nodes_[a].z < nodes_[b].z;
                return a > b;
              });
  }
  size_t out = 0;
  for (size_t k = 0; k < drawCount_; ++k) {
    const Index i = drawOrder_[k];
    const NodeInfo& info = info_[i];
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
        d.matteNode = info_[info.matte].skeletonNode;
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
  Locator l;
  if (poseIndex >= nodes_.size()) return l;
  Affine m = nodes_[poseIndex].world;
  const Vec3& p = pivot_[poseIndex];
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
  for (Index i = 0; i < info_.size(); ++i) {
    const SkeletonNode& n = project_->nodes[info_[i].skeletonNode];
    if (!includeMattes && n.inMatte) continue;
    if (project_->str(n.name) == name) return i;
  }
  return kNoIndex;
}

Locator ClipPose::locator(std::string_view nodeName) const { return locatorOf(findNode(nodeName, false)); }

double ClipPose::channelValue(Index poseIndex, Channel channel) const {
  const NodeInfo& info = info_[poseIndex];
  if (info.channelSet == kNoIndex) return 0;
  return eval::channelValue(*project_, project_->channelSets[info.channelSet], channel, frame_, 0);
}

size_t ClipPose::memoryBytes() const {
  auto bytes = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  return sizeof(*this) + bytes(info_) + bytes(playNodeOffset_) + bytes(sheetOfPlay_) + bytes(skinOfGroup_) +
         bytes(nodes_) + bytes(pivot_) + bytes(rest_) + bytes(restEnd_) + bytes(deformEnd_) + bytes(draws_) +
         bytes(drawOrder_) + bytes(bones_) + bytes(boneList_) + bytes(boneOfPose_);
}

}  // namespace hrt
