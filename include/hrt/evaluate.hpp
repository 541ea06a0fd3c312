// Evaluating a clip at a frame: pure functions of (project, clip, frame, settings) that fill
// caller-owned buffers. A ClipPose allocates its buffers once, when it is created; evaluating
// allocates nothing.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include "hrt/export.hpp"
#include "hrt/error.hpp"
#include "hrt/project.hpp"

namespace hrt {

namespace eval {
struct PoseAccess;   // the library's own view of a pose's state (src/eval/clip_pose_state.hpp)
}

struct Vec2 {
  double x = 0, y = 0;
};

// A point through an affine matrix (column vectors): (a·x + c·y + tx, b·x + d·y + ty), e.g. a
// node's world matrix applied to a point in its local space.
inline Vec2 apply(const Affine& m, Vec2 p) { return {m.a * p.x + m.c * p.y + m.tx, m.b * p.x + m.d * p.y + m.ty}; }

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

// The pose of one clip at a frame: every node's matrix, z, opacity and drawing, the draw list and
// the bones. What does not depend on the instance (the clip's evaluation plan, ClipData) is shared
// by every ClipPose of the clip through the Project; a ClipPose holds only this frame's state.
// Copies are independent poses of the same clip (a crowd copies one). A moved-from pose may only be
// assigned to or destroyed.
class HRT_API ClipPose {
 public:
  // Sets up buffers for one clip of `project`, which must outlive this object.
  ClipPose(const Project& project, Index clip);
  ClipPose(const ClipPose& other);
  ClipPose& operator=(const ClipPose& other);
  ClipPose(ClipPose&&) noexcept;
  ClipPose& operator=(ClipPose&&) noexcept;
  ~ClipPose();

  // Resolution of every play's sheet (reference §8: that name where a sheet has it, else that
  // sheet's first one; "" is the first of every sheet). A name no sheet of the project has is an
  // error, and the resolution in use stays.
  Status setResolution(std::string_view resolution);
  // Skin shown by one skin group (by group index within the clip) or kAllSkins.
  void setSkin(Index clipGroup, int32_t skinId);
  int32_t skinOfGroup(Index clipGroup) const;   // kAllSkins for a group out of range

  // Matrix above every root node (identity by default): a prop hangs off its anchor this way.
  void setRootTransform(const Affine& root);

  // Evaluates every node, the draw list and the bones at `frame` (1-based, fractional allowed).
  void evaluate(double frame);

  // True when `other` (another clip of the same project) can be blended with this one: its plays
  // bind the same skeletons and sprite sheets, in the same order.
  bool canBlendWith(const ClipPose& other) const;
  // Crossfade: evaluates this clip at `frame` blended with `from` at `fromFrame`. Every channel is
  // interpolated by `weight` (0: `from`, 1: this clip), rotations the shortest way round; drawings
  // are `from`'s while weight < 0.5 and this clip's from then on. Requires canBlendWith(from).
  void evaluateBlended(double frame, const ClipPose& from, double fromFrame, double weight);

  const Project& project() const;
  Index clip() const;
  double frame() const;
  // Every node of every play: play p's nodes start at playNodeOffset(p), in skeleton order.
  std::span<const NodePose> nodes() const;
  Index playNodeOffset(Index play) const;
  Index sheetOfPlay(Index play) const;
  // Render order: first = drawn first (back).
  std::span<const DrawItem> draws() const;
  std::span<const BonePose> bones() const;
  std::span<const Index> boneIndices() const;
  // Locator (reference §9) of the first node with this name across plays, normal children only.
  Locator locator(std::string_view nodeName) const;
  Locator locatorOf(Index poseIndex) const;
  // Pose index of the first node named so (build order, plays in order), or kNoIndex.
  Index findNode(std::string_view nodeName, bool includeMattes = true) const;
  // Channel value of a pose node at the current frame (for inspectors and locators); a channel
  // the node does not animate has its default (channelDefault: scales and opacity 1).
  double channelValue(Index poseIndex, Channel channel) const;
  // Pose index -> play.
  Index playOfPose(Index poseIndex) const;
  Index skeletonNodeOf(Index poseIndex) const;
  // The node's exposures (count 0: it has no drawings).
  Range nodeDrawing(Index poseIndex) const;
  // True when bones deform this node's drawings.
  bool isDeformed(Index poseIndex) const;

  // Bytes this instance owns (its own buffers and itself), not counting the plan its copies share.
  size_t instanceBytes() const;

 private:
  friend struct eval::PoseAccess;
  struct State;   // src/eval/clip_pose_state.hpp
  std::unique_ptr<State> s_;
};

// Curve values (animation.xml), as the reference's curve views compute them.
HRT_API float evaluateCurve(const Project& project, Index curve, double frame);
// 3D curves (catmull, pivot). For a catmull, `velocity` (a float curve or kNoIndex) gives the
// fraction of arc length; without it the fraction is (frame − 1)/(lastLockedInTime − 1).
HRT_API Vec3 evaluateCurve3(const Project& project, Index curve, double frame, Index velocity = kNoIndex);

}  // namespace hrt
