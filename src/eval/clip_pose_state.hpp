// A ClipPose's own state: only what changes from frame to frame (and the looks it was given); the
// plan is the clip's ClipData, shared by every pose of the clip.
#pragma once

#include <memory>
#include <vector>

#include "eval/clip_plan.hpp"
#include "eval/curve_segments.hpp"
#include "hrt/evaluate.hpp"

namespace hrt {

struct ClipPose::State {
  struct RestValues {
    double x, y, length, rotation;
  };

  State(const Project& project, Index clip);

  Index exposureAt(Index poseIndex, float frame) const;
  void evaluateCurves(float frame);
  void evaluateNodes(double frame, const State* from, double fromFrame, double weight);
  void buildDrawList();

  const Project* project_;
  Index clip_;
  double frame_ = 0;
  bool blended_ = false;   // the last evaluation was a crossfade
  Affine root_;
  std::shared_ptr<const eval::ClipPlan> plan_;   // the clip's, shared through the Project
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

namespace eval {
struct PoseAccess {
  static const ClipPose::State& state(const ClipPose& pose) { return *pose.s_; }
};
}  // namespace eval

}  // namespace hrt
