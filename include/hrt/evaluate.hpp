// Evaluating a clip at a frame: pure functions of (project, clip, frame, settings) that fill
// caller-owned buffers. A ClipPose allocates its buffers once, when it is created; evaluating
// allocates nothing.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "hrt/project.hpp"

namespace hrt {

struct Vec2 {
  double x = 0, y = 0;
};

struct Vec3 {
  double x = 0, y = 0, z = 0;
};

struct NodePose {
  Affine world;              // Model(node), reference §4
  double z = 0;              // world z (sum of the quantised z of the node and its ancestors)
  float opacity = 1;         // the node's own opacity channel (not inherited)
  Index sprite = kNoIndex;   // sprite shown at this frame in the chosen sheet, or kNoIndex
  Index exposure = kNoIndex; // the exposure showing it (Project::exposures), or kNoIndex
};

enum class MaskMode : uint8_t { None, Cutter, InverseCutter };

struct DrawItem {
  Index play;                // index into the clip's plays (0-based, clip-relative)
  Index node;                // skeleton node index (Project::nodes)
  Index poseIndex;           // index into ClipPose::nodes()
  Index sheet;               // Project::sheets
  Index sprite;              // Project::sprites
  Affine matrix;             // Model(node) · SpriteLocal: sprite pixels → world
  double z;
  float opacity;
  MaskMode mask = MaskMode::None;
  Index matteNode = kNoIndex;     // skeleton node of the matte drawing
  Index matteSprite = kNoIndex;
  Affine matteMatrix;             // Model(matte) · SpriteLocal(matte)
  Range bones;                    // into ClipPose::boneIndices(): bones deforming it (count 0: rigid)
};

// A bone of a deformation (reference §10), with the four frames in world space.
struct BonePose {
  Index play;
  Index node;                // skeleton node
  Index parentBone = kNoIndex;   // index into bones(), or kNoIndex
  Affine restStart, restEnd, deformStart, deformEnd;
  double restLength = 0, deformLength = 0;
};

struct Locator {
  double x = 0, y = 0, z = 0;
  double rotationDegrees = 0;    // counter-clockwise
  double scaleX = 1, scaleY = 1;
  bool valid = false;
};

// Which skin each skin group of the clip shows. kAllSkins (the default) reproduces Toon Boom's
// runtime: every exposure takes part and the first one in file order that covers the frame wins.
inline constexpr int32_t kAllSkins = -1;

class ClipPose {
 public:
  // Sets up buffers for one clip of `project`, which must outlive this object.
  ClipPose(const Project& project, Index clip);

  // Resolution of every play's sheet (reference §8: that name if present, else the first one).
  void setResolution(std::string_view resolution);
  // Skin shown by one skin group (by group index within the clip) or kAllSkins.
  void setSkin(Index clipGroup, int32_t skinId);

  // Matrix above every root node (identity by default): a prop hangs off its anchor this way.
  void setRootTransform(const Affine& root) { root_ = root; }

  // Evaluates every node, the draw list and the bones at `frame` (1-based, fractional allowed).
  void evaluate(double frame);

  // True when `other` (another clip of the same project) can be blended with this one: its plays
  // bind the same skeletons and sprite sheets, in the same order.
  bool canBlendWith(const ClipPose& other) const;
  // Crossfade: evaluates this clip at `frame` blended with `from` at `fromFrame`. Every channel is
  // interpolated by `weight` (0: `from`, 1: this clip), rotations the shortest way round; drawings
  // are `from`'s while weight < 0.5 and this clip's from then on. Requires canBlendWith(from).
  void evaluateBlended(double frame, const ClipPose& from, double fromFrame, double weight);

  const Project& project() const { return *project_; }
  Index clip() const { return clip_; }
  double frame() const { return frame_; }
  // Every node of every play: play p's nodes start at playNodeOffset(p), in skeleton order.
  std::span<const NodePose> nodes() const { return nodes_; }
  Index playNodeOffset(Index play) const { return playNodeOffset_[play]; }
  Index sheetOfPlay(Index play) const { return sheetOfPlay_[play]; }
  // Render order: first = drawn first (back).
  std::span<const DrawItem> draws() const { return std::span(draws_.data(), drawCount_); }
  std::span<const BonePose> bones() const { return bones_; }
  std::span<const Index> boneIndices() const { return boneList_; }
  // Locator (reference §9) of the first node with this name across plays, normal children only.
  Locator locator(std::string_view nodeName) const;
  Locator locatorOf(Index poseIndex) const;
  // Pose index of the first node named so (build order, plays in order), or kNoIndex.
  Index findNode(std::string_view nodeName, bool includeMattes = true) const;
  // Channel value of a pose node at the current frame (for inspectors and locators).
  double channelValue(Index poseIndex, Channel channel) const;
  // Pose index -> play.
  Index playOfPose(Index poseIndex) const;
  Index skeletonNodeOf(Index poseIndex) const { return info_[poseIndex].skeletonNode; }
  // The node's exposures (count 0: it has no drawings).
  Range nodeDrawing(Index poseIndex) const { return info_[poseIndex].drawing; }
  // Bytes this pose holds (the object and its buffers).
  size_t memoryBytes() const;
  // True when bones deform this node's drawings.
  bool isDeformed(Index poseIndex) const { return info_[poseIndex].bones.count > 0; }

 private:
  // What does not change from frame to frame, per pose node.
  struct NodeInfo {
    Index skeletonNode;
    Index parent;            // pose index or kNoIndex
    Index channelSet;        // Project::channelSets or kNoIndex
    Range drawing;           // exposures
    Index group;             // clip-relative skin group or kNoIndex
    Index play;
    MaskMode mask;           // applied to this node's draws when its matte shows a drawing
    Index matte;             // pose index of the matte drawing
    Range bones;             // into boneList_: bones that deform this node's drawing
    uint8_t candidate;       // drawn when it shows a sprite
    uint8_t deformMatte;     // inside a deform effect's matte subtree
    uint8_t hasDeform;
  };
  struct RestValues {
    double x, y, length, rotation;
  };

  void buildBonesAndMasks();
  Index exposureAt(const NodeInfo& info, float frame) const;
  void evaluateNodes(double frame, const ClipPose* from, double fromFrame, double weight);
  void buildDrawList();

  const Project* project_;
  Index clip_;
  double frame_ = 0;
  Affine root_;
  std::vector<NodeInfo> info_;
  std::vector<Index> playNodeOffset_;
  std::vector<Index> sheetOfPlay_;
  std::vector<int32_t> skinOfGroup_;   // per clip group
  std::vector<NodePose> nodes_;
  std::vector<Vec3> pivot_;            // per node, this frame (locators)
  std::vector<RestValues> rest_;       // per node, this frame (bone conjugation)
  std::vector<Affine> restEnd_, deformEnd_;   // per node, this frame (deform mattes)
  std::vector<DrawItem> draws_;
  std::vector<Index> drawOrder_;
  size_t drawCount_ = 0;
  std::vector<BonePose> bones_;
  std::vector<Index> boneList_;        // bone indices per node (NodeInfo::bones)
  std::vector<Index> boneOfPose_;      // per pose node: bone index or kNoIndex
};

// Curve values (animation.xml), as the reference's curve views compute them.
float evaluateCurve(const Project& project, Index curve, double frame);
// 3D curves (catmull, pivot). For a catmull, `velocity` (a float curve or kNoIndex) gives the
// fraction of arc length; without it the fraction is (frame − 1)/(lastLockedInTime − 1).
Vec3 evaluateCurve3(const Project& project, Index curve, double frame, Index velocity = kNoIndex);

}  // namespace hrt
