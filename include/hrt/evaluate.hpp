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
struct ClipPlan;

// Internal to evaluation, kept per instance: where the current frame falls on the keys of one
// timing group of curves (src/eval/curve_segments.hpp).
enum class SegmentMode : uint8_t { First, Last, Hold, Inside };
struct SegmentState {
  uint32_t right = 0;        // the segment's right key R (its left key L is right − 1)
  SegmentMode mode = SegmentMode::First;   // First/Last: y of that end; Hold: y_L; Inside: at u
  float u = 0;               // bezier parameter (Inside)
  float hint = -1;           // Newton's starting guess, kept between frames (never changes results)
};
}  // namespace eval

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

class HRT_API ClipPose {
 public:
  // Sets up buffers for one clip of `project`, which must outlive this object.
  ClipPose(const Project& project, Index clip);

  // Resolution of every play's sheet (reference §8: that name where a sheet has it, else that
  // sheet's first one; "" is the first of every sheet). A name no sheet of the project has is an
  // error, and the resolution in use stays.
  Status setResolution(std::string_view resolution);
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
  Index playNodeOffset(Index play) const;
  Index sheetOfPlay(Index play) const { return sheetOfPlay_[play]; }
  // Render order: first = drawn first (back).
  std::span<const DrawItem> draws() const { return std::span(draws_.data(), drawCount_); }
  std::span<const BonePose> bones() const { return bones_; }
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
  struct RestValues {
    double x, y, length, rotation;
  };

  Index exposureAt(Index poseIndex, float frame) const;
  void evaluateCurves(float frame);
  void evaluateNodes(double frame, const ClipPose* from, double fromFrame, double weight);
  void buildDrawList();

  const Project* project_;
  Index clip_;
  double frame_ = 0;
  bool blended_ = false;   // the last evaluation was a crossfade
  Affine root_;
  // Everything that depends only on the clip: shared by copies of this pose (a crowd copies one).
  std::shared_ptr<const eval::ClipPlan> plan_;
  std::vector<Index> sheetOfPlay_;
  std::vector<int32_t> skinOfGroup_;   // per clip group
  std::vector<NodePose> nodes_;
  std::vector<Vec3> pivot_;            // per node with an animated pivot, this frame (locators); every
                                       // node with a pivot channel once evaluated blended
  std::vector<RestValues> rest_;       // likewise per node with animated rest values (bone conjugation)
  std::vector<Affine> restEnd_, deformEnd_;   // per deform-matte node that is not a bone, this frame
  std::vector<eval::SegmentState> segments_;  // per timing group of the plan, this frame
  std::vector<float> curveValues_;     // per animated curve of the plan, this frame
  std::vector<DrawItem> draws_;
  std::vector<Index> drawOrder_;
  size_t drawCount_ = 0;
  std::vector<BonePose> bones_;
};

// Curve values (animation.xml), as the reference's curve views compute them.
HRT_API float evaluateCurve(const Project& project, Index curve, double frame);
// 3D curves (catmull, pivot). For a catmull, `velocity` (a float curve or kNoIndex) gives the
// fraction of arc length; without it the fraction is (frame − 1)/(lastLockedInTime − 1).
HRT_API Vec3 evaluateCurve3(const Project& project, Index curve, double frame, Index velocity = kNoIndex);

}  // namespace hrt
