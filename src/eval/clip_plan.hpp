// What evaluating one clip needs that does not change from frame to frame or from instance to
// instance, worked out once when the first ClipPose of the clip is created and shared by its
// copies: the node table, bone and mask structure, every constant channel value folded in, the
// local matrix of every node whose channels are all constant, and the animated curves grouped by
// key timing (curves whose keys and handles have the same x share the segment search and the
// bezier solve).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "eval/node_channels.hpp"
#include "hrt/evaluate.hpp"

namespace hrt::eval {

struct PlanNodeInfo {
  Index skeletonNode;
  Index parent;            // pose index or kNoIndex
  Index channelSet;        // Project::channelSets or kNoIndex
  Range drawing;           // exposures
  Index group;             // clip-relative skin group or kNoIndex
  Index play;
  MaskMode mask;           // applied to this node's draws when its matte shows a drawing
  Index matte;             // pose index of the matte drawing
  Range bones;             // into ClipPlan::boneList: bones that deform this node's drawing
  uint8_t candidate;       // drawn when it shows a sprite
  uint8_t deformMatte;     // inside a deform effect's matte subtree
  uint8_t hasDeform;
  uint8_t hasTransform;
  uint8_t disjointExposures;   // sorted, non-overlapping: at most one covers any frame
};

// Curves with identical key timing: one segment search (and bezier solve) per frame for all.
struct TimingGroup {
  CurveKind kind;            // Bezier or Linear
  uint8_t sorted;            // keys' x never decrease
  Index firstPoint;          // points of the first curve of the group
  uint32_t count;
};

// An animated float curve (bezier or linear with ≥ 2 points), evaluated once per frame.
struct PlanCurve {
  Index group;
  CurveKind kind;
  Index firstPoint;
  uint32_t count;
};

// One animated input of a node's values.
struct ValueSource {
  enum class Kind : uint8_t { Float, Path, Pivot } kind = Kind::Float;
  uint8_t hasVelocity = 0;   // Path on a catmull with a velocity channel
  double NodeValues::*slot = nullptr;   // Float: the value it sets
  Index curve = kNoIndex;    // Float: PlanCurve; Path, Pivot: Project::curves
  Index velocityCurve = kNoIndex;   // PlanCurve of the velocity, or kNoIndex (then the constant)
  double velocityConstant = 0;
  Index distances = kNoIndex;       // Path on a catmull: its appendCatmullDistances in ClipPlan::catmullDistances
};

// cos and sin of the angles nodeLocal rotates by that do not change from frame to frame, worked out
// once (the same calls nodeLocal would make, so the results are bit for bit the same).
struct LocalTrig {
  uint8_t rotation = 0, skew = 0, deform = 0, rest = 0;   // which of the pairs below hold
  double rotationCos = 1, rotationSin = 0;   // of θ
  double skewSin = 0, skewCos = 1;           // of the skew in radians
  double deformCos = 1, deformSin = 0;       // of the deform rotation
  double restCos = 1, restSin = 0;           // of −rθ (undoing the rest rotation)
};

struct PlanNode {
  NodeValues base;           // every constant value; animated ones are overwritten per frame
  uint32_t firstSource = 0, sourceCount = 0;   // into ClipPlan::sources
  uint8_t constant = 0;      // no animated input: `local` and `localZ` hold for every frame
  uint8_t restConstant = 1;  // no animated rest value: `pa`, `paInverse` hold for every frame
  Affine local;
  double localZ = 0;
  Affine pa, paInverse;      // P = T(rx, ry) · R(rθ) · T(rL, 0), conjugating deformed children
  double restCos = 1, restSin = 0;   // of the rest rotation, when restConstant
  double deformCos = 1, deformSin = 0;   // of the deform rotation, when constant
  // Slots in the instance. Those of animated values are numbered first: an instance keeps only
  // those until it is first evaluated blended (then every value varies).
  Index restSlot = kNoIndex;    // hasDeform: its rest values
  Index matteSlot = kNoIndex;   // deformMatte and not a bone: its rest/deform end frames (a bone's
                                // are in its BonePose)
  Index pivotSlot = kNoIndex;   // has a pivot channel: its pivot (locators)
  uint8_t pivotAnimated = 0;    // its pivot curve is not constant
  LocalTrig trig;               // of its constant angles
};

struct ClipPlan {
  std::vector<PlanNodeInfo> info;
  std::vector<PlanNode> nodes;
  std::vector<ValueSource> sources;
  std::vector<TimingGroup> groups;
  std::vector<PlanCurve> curves;
  std::vector<Index> playNodeOffset;   // per play, and the total at the end
  std::vector<Index> boneList;         // bone indices per node (PlanNodeInfo::bones)
  std::vector<Index> boneOfPose;       // per pose node: bone index or kNoIndex
  std::vector<BonePose> bones;         // play, node, parentBone of every bone
  std::vector<double> catmullDistances;   // the catmull paths' sample sums (ValueSource::distances)
  size_t candidates = 0;
  uint32_t restSlots = 0, matteSlots = 0, pivotSlots = 0;
  uint32_t animatedRestSlots = 0, animatedPivotSlots = 0;   // the first slots: animated values
};

std::shared_ptr<const ClipPlan> buildClipPlan(const Project& project, Index clip);
// The clip's plan from the Project's ClipData, built on first use (thread-safe).
std::shared_ptr<const ClipPlan> sharedClipPlan(const Project& project, Index clip);

// Local = T(p + o) · R(θ) · K(s) · S · T(−p), then the deform part, without the conjugation by
// ancestors' rest frames (reference §4). Rotations and skews of exactly 0 are skipped (they would
// multiply by 1 and add 0).
// `deform` receives cos and sin of the deform rotation (1, 0 without it), which the deform-matte
// frames reuse.
struct CosSin {
  double c = 1, s = 0;
};
// `trig` (may be null) holds cos and sin of the angles that are constant.
Affine nodeLocal(const NodeValues& v, bool hasTransform, bool hasDeform, double& localZ, CosSin& deform,
                 const LocalTrig* trig = nullptr);
// P = T(rx, ry) · R(rθ) · T(rL, 0) of a node with rest values.
Affine restFrame(double x, double y, double rotation, double length);

}  // namespace hrt::eval
