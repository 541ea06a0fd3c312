#include "binary/verify_model.hpp"

#include "binary/format.hpp"
#include "model/relative_path.hpp"

#include <cmath>
#include <optional>

namespace hrt::binary {

namespace {

class Verifier {
 public:
  Verifier(const Project& p, const std::string& file, const std::function<uint64_t(uint32_t)>& offsets,
           const LoadLimits& limits)
      : p_(p), file_(file), offsets_(offsets), limits_(limits) {}

  Status run() {
    checkClips();
    checkSkeletons();
    checkCurves();
    checkBindings();
    checkSheets();
    if (error_) return *error_;
    return {};
  }

 private:
  template <class T>
  bool fail(Section section, size_t index, const std::string& what) {
    if (!error_) {
      const auto id = static_cast<uint32_t>(section);
      error_ = Error{ErrorCode::Corrupt, Location{file_, 0, static_cast<int64_t>(offsets_(id) + index * sizeof(T))},
                     what + " (section " + std::to_string(id) + ", element " + std::to_string(index) + ")"};
    }
    return false;
  }
  bool str(StringRef s) const { return uint64_t{s.offset} + s.size <= p_.strings.size(); }
  static bool range(Range r, size_t size) { return uint64_t{r.first} + r.count <= size; }
  static bool index(Index i, size_t size, bool optional) { return (optional && i == kNoIndex) || i < size; }
  bool frame(double f) const { return std::isfinite(f) && std::fabs(f) <= limits_.maxFrame; }

  void checkClips() {
    for (size_t i = 0; i < p_.clips.size() && !error_; ++i) {
      const Clip& c = p_.clips[i];
      if (!str(c.name) || c.kind > ClipKind::Props || !range(c.plays, p_.plays.size()) ||
          !range(c.sounds, p_.sounds.size()) || !range(c.anchors, p_.anchors.size()) ||
          !range(c.metas, p_.metas.size()) || !range(c.skins, p_.skins.size()) ||
          !range(c.groups, p_.groups.size()) || !frame(c.length) || !std::isfinite(c.framerate)) {
        fail<Clip>(Section::clips, i, "clip has an invalid name, kind, range or length");
        return;
      }
      for (Index k = c.plays.first; k < c.plays.end(); ++k) {
        const Play& play = p_.plays[k];
        if (!str(play.name) || play.binding >= p_.bindings.size() ||
            p_.bindings[play.binding].skeleton >= p_.skeletons.size()) {
          fail<Play>(Section::plays, k, "play has an invalid name or binding");
          return;
        }
        const uint32_t nodes = p_.skeletons[p_.bindings[play.binding].skeleton].nodes.count;
        if (!range({play.groupOfNode, nodes}, p_.nodeGroups.size())) {
          fail<Play>(Section::plays, k, "play's skin groups lie outside the node group table");
          return;
        }
        for (Index g = play.groupOfNode; g < play.groupOfNode + nodes; ++g) {
          const Index group = p_.nodeGroups[g];
          if (group != kNoIndex && (group < c.groups.first || group >= c.groups.end())) {
            fail<Index>(Section::nodeGroups, g, "node's skin group is not one of its clip's groups");
            return;
          }
        }
      }
      for (Index k = c.sounds.first; k < c.sounds.end(); ++k) {
        const Sound& s = p_.sounds[k];
        if (!str(s.name) || !str(s.path) || !frame(s.time)) fail<Sound>(Section::sounds, k, "sound has an invalid name or time");
        else if (!model::normalizeRelativePath(p_.str(s.path))) fail<Sound>(Section::sounds, k, "sound's path leads outside the export");
      }
    }
    for (size_t i = 0; i < p_.anchors.size(); ++i) {
      if (!str(p_.anchors[i].node) || !str(p_.anchors[i].play)) fail<Anchor>(Section::anchors, i, "anchor has an invalid name");
    }
    for (size_t i = 0; i < p_.metas.size(); ++i) {
      const Meta& m = p_.metas[i];
      if (!str(m.name) || !str(m.value) || !str(m.node) || !str(m.play)) fail<Meta>(Section::metas, i, "meta has an invalid string");
    }
    for (size_t i = 0; i < p_.skins.size(); ++i) {
      if (!str(p_.skins[i].name)) fail<Skin>(Section::skins, i, "skin has an invalid name");
    }
    for (size_t i = 0; i < p_.groups.size(); ++i) {
      if (!str(p_.groups[i].name)) fail<Group>(Section::groups, i, "group has an invalid name");
    }
  }

  // Trees: parents before children inside their skeleton, subtrees nested, mattes inside their
  // effect's span, so every walk over them ends.
  void checkSkeletons() {
    for (size_t s = 0; s < p_.skeletons.size() && !error_; ++s) {
      const Skeleton& sk = p_.skeletons[s];
      if (!str(sk.name) || !range(sk.nodes, p_.nodes.size()) || sk.nodes.count > limits_.maxNodesPerSkeleton) {
        fail<Skeleton>(Section::skeletons, s, "skeleton has an invalid name or node range");
        return;
      }
      const Index first = sk.nodes.first, end = sk.nodes.end();
      for (Index i = first; i < end; ++i) {
        const SkeletonNode& n = p_.nodes[i];
        const bool ok = str(n.name) && n.kind <= NodeKind::DeformRoot &&
                        (n.parent == kNoIndex || (n.parent >= first && n.parent < i)) &&
                        n.subtreeEnd > i && n.subtreeEnd <= end &&
                        (n.effectOwner == kNoIndex || (n.effectOwner >= first && n.effectOwner < i)) &&
                        (!n.inMatte || n.effectOwner != kNoIndex) && n.depth <= limits_.maxTreeDepth &&
                        (n.matte == kNoIndex ||
                         (n.matte > i && n.matte < n.subtreeEnd && p_.nodes[n.matte].subtreeEnd <= n.subtreeEnd));
        if (!ok) {
          fail<SkeletonNode>(Section::nodes, i, "node breaks the tree order (parent, subtree, matte or effect link)");
          return;
        }
      }
    }
  }

  void checkCurves() {
    if (p_.curves.size() > limits_.maxCurves) fail<Curve>(Section::curves, 0, "too many curves");
    for (size_t a = 0; a < p_.animations.size(); ++a) {
      if (!str(p_.animations[a].name) || !range(p_.animations[a].curves, p_.curves.size())) {
        fail<Animation>(Section::animations, a, "animation has an invalid name or curve range");
      }
    }
    for (size_t i = 0; i < p_.curves.size() && !error_; ++i) {
      const Curve& c = p_.curves[i];
      size_t points = 0;
      switch (c.kind) {
        case CurveKind::Bezier: points = p_.bezierPoints.size(); break;
        case CurveKind::Linear: points = p_.linearPoints.size(); break;
        case CurveKind::Catmull: points = p_.catmullPoints.size(); break;
        case CurveKind::Pivot: points = p_.pivotPoints.size(); break;
        default: fail<Curve>(Section::curves, i, "curve has an unknown kind"); return;
      }
      if (!str(c.name) || !range(c.points, points) || c.points.count > limits_.maxPointsPerCurve) {
        fail<Curve>(Section::curves, i, "curve has an invalid name or point range");
      }
    }
  }

  void checkBindings() {
    for (size_t i = 0; i < p_.channelSets.size() && !error_; ++i) {
      const ChannelSet& cs = p_.channelSets[i];
      if (!range({cs.firstRef, cs.count()}, p_.channelRefs.size())) {
        fail<ChannelSet>(Section::channelSets, i, "channel set's channels lie outside the channel table");
        return;
      }
    }
    for (size_t i = 0; i < p_.channelRefs.size(); ++i) {
      if (!index(p_.channelRefs[i].curve, p_.curves.size(), true)) {
        fail<ChannelRef>(Section::channelRefs, i, "channel names a curve that does not exist");
        return;
      }
    }
    for (size_t i = 0; i < p_.drawingAnimations.size(); ++i) {
      const DrawingAnimation& d = p_.drawingAnimations[i];
      if (!str(d.name) || !index(d.sheetGroup, p_.sheetGroups.size(), true)) {
        fail<DrawingAnimation>(Section::drawingAnimations, i, "drawing animation has an invalid name or sheet");
      }
    }
    for (size_t i = 0; i < p_.exposures.size(); ++i) {
      const Exposure& e = p_.exposures[i];
      if (!frame(e.frame) || !frame(e.repeat) || !frame(e.weightFrame)) {
        fail<Exposure>(Section::exposures, i, "exposure has a frame that is not finite or beyond the limit");
      }
    }
    for (size_t i = 0; i < p_.bindings.size() && !error_; ++i) {
      const Binding& b = p_.bindings[i];
      if (b.skeleton >= p_.skeletons.size() || !index(b.animation, p_.animations.size(), true) ||
          !index(b.drawingAnimation, p_.drawingAnimations.size(), true) ||
          !index(b.sheetGroup, p_.sheetGroups.size(), true)) {
        fail<Binding>(Section::bindings, i, "binding names a skeleton, animation, drawing animation or sheet that does not exist");
        return;
      }
      const uint32_t nodes = p_.skeletons[b.skeleton].nodes.count;
      if (!range({b.channelSetOfNode, nodes}, p_.nodeChannelSets.size()) ||
          !range({b.drawingOfNode, nodes}, p_.nodeDrawings.size())) {
        fail<Binding>(Section::bindings, i, "binding's per-node tables lie outside their arrays");
        return;
      }
      const uint32_t keys = b.sheetGroup == kNoIndex ? 0 : p_.sheetGroups[b.sheetGroup].keyCount;
      for (Index k = 0; k < nodes; ++k) {
        if (!index(p_.nodeChannelSets[b.channelSetOfNode + k], p_.channelSets.size(), true)) {
          fail<Index>(Section::nodeChannelSets, b.channelSetOfNode + k, "node names a channel set that does not exist");
          return;
        }
        const Range r = p_.nodeDrawings[b.drawingOfNode + k];
        if (!range(r, p_.exposures.size()) || r.count > limits_.maxExposuresPerDrawing) {
          fail<Range>(Section::nodeDrawings, b.drawingOfNode + k,
                      "node's exposures lie outside the exposure table or are more than the limit");
          return;
        }
        for (Index e = r.first; e < r.end() && b.sheetGroup != kNoIndex; ++e) {
          if (p_.exposures[e].spriteKey >= keys) {
            fail<Exposure>(Section::exposures, e, "exposure names a sprite key its sheet does not have");
            return;
          }
        }
      }
    }
  }

  void checkSheets() {
    for (size_t g = 0; g < p_.sheetGroups.size() && !error_; ++g) {
      const SheetGroup& group = p_.sheetGroups[g];
      if (!str(group.name) || !range(group.sheets, p_.sheets.size())) {
        fail<SheetGroup>(Section::sheetGroups, g, "sheet group has an invalid name or sheet range");
        return;
      }
      for (Index s = group.sheets.first; s < group.sheets.end(); ++s) {
        const Sheet& sheet = p_.sheets[s];
        if (sheet.spriteOfKey.count != group.keyCount) {
          fail<Sheet>(Section::sheets, s, "sheet's sprite table does not match its group's keys");
          return;
        }
      }
    }
    for (size_t s = 0; s < p_.sheets.size() && !error_; ++s) {
      const Sheet& sheet = p_.sheets[s];
      const auto side = static_cast<int64_t>(limits_.maxImageSide);
      if (!str(sheet.resolution) || !str(sheet.filename) || !range(sheet.spriteOfKey, p_.spriteSlots.size()) ||
          !range(sheet.image, p_.imageBytes.size()) || sheet.width < 0 || sheet.height < 0 ||
          sheet.width > side || sheet.height > side) {
        fail<Sheet>(Section::sheets, s, "sheet has an invalid string, size or range");
      }
    }
    for (size_t i = 0; i < p_.spriteSlots.size(); ++i) {
      if (!index(p_.spriteSlots[i], p_.sprites.size(), true)) {
        fail<Index>(Section::spriteSlots, i, "sprite slot names a sprite that does not exist");
        return;
      }
    }
    const auto side = static_cast<int32_t>(limits_.maxImageSide);
    for (size_t i = 0; i < p_.sprites.size(); ++i) {
      const Sprite& s = p_.sprites[i];
      if (!str(s.name) || !str(s.sourceImage) || s.w < 0 || s.h < 0 || s.w > side || s.h > side) {
        fail<Sprite>(Section::sprites, i, "sprite has an invalid name or size");
        return;
      }
    }
    // Texture pages: none, or one entry per sprite naming a packed sheet (kNoIndex: its own).
    if (!p_.spriteTextures.empty() && p_.spriteTextures.size() != p_.sprites.size()) {
      fail<Index>(Section::spriteTextures, 0, "sprite texture table does not have one entry per sprite");
      return;
    }
    for (size_t i = 0; i < p_.spriteTextures.size(); ++i) {
      const Index t = p_.spriteTextures[i];
      if (!index(t, p_.sheets.size(), true) || (t != kNoIndex && !p_.sheets[t].packed)) {
        fail<Index>(Section::spriteTextures, i, "sprite texture names no packed sheet");
        return;
      }
    }
  }

  const Project& p_;
  const std::string& file_;
  const std::function<uint64_t(uint32_t)>& offsets_;
  const LoadLimits& limits_;
  std::optional<Error> error_;
};

}  // namespace

Status verifyModel(const Project& project, const std::string& file,
                   const std::function<uint64_t(uint32_t)>& sectionOffset, const LoadLimits& limits) {
  return Verifier(project, file, sectionOffset, limits).run();
}

}  // namespace hrt::binary
