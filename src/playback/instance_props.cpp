// Props on anchors (reference §9): their own time, the anchor's matrix, drawn just under the
// anchor's drawing (§5); and the instance's draw data with them spliced in.
#include <algorithm>

#include "hrt/playback.hpp"
#include "playback/instance_parts.hpp"

namespace hrt {

Result<PropId> ClipInstance::attachProp(std::string_view propsClip, std::string_view prop, std::string_view anchorNode,
                                        std::string_view parentPlay) {
  const Project& pr = *project_;
  const Index clip = pr.findClip(propsClip);
  if (clip == kNoIndex) return runtimeError(ErrorCode::NotFound, "no props clip named '" + std::string(propsClip) + "'");
  const Clip& c = pr.clips[clip];
  if (c.kind != ClipKind::Props) return runtimeError(ErrorCode::InvalidArgument, "'" + std::string(propsClip) + "' is a stage, not a props clip");
  Index play = kNoIndex;
  for (Index p = 0; p < c.plays.count && play == kNoIndex; ++p) {
    if (pr.str(pr.plays[c.plays.first + p].name) == prop) play = p;
  }
  if (play == kNoIndex) {
    return runtimeError(ErrorCode::NotFound, "props clip '" + std::string(propsClip) + "' has no prop named '" + std::string(prop) + "'");
  }
  if (!current_.slot) return runtimeError(ErrorCode::State, "attachProp: play a clip first, the prop hangs off one of its nodes");

  auto p = std::make_unique<Prop>(pr, clip);
  p->play = play;
  p->anchorName = anchorNode;
  p->parentPlay = parentPlay;
  configure(p->slot);
  PlayOptions still;
  still.mode = PlayMode::Static;
  still.firstFrame = 1;
  if (Status s = p->timeline.start(still, c.length, framesPerSecond(c, still)); !s) return s.error();
  resolveAnchor(*p);
  if (p->anchorPose == kNoIndex) {
    return runtimeError(ErrorCode::NotFound,
                     "clip '" + std::string(pr.clipName(current_.slot->clip)) + "' has no node named '" +
                         std::string(anchorNode) + "' with drawings" +
                         (parentPlay.empty() ? std::string() : " in play '" + std::string(parentPlay) + "'"));
  }
  props_.push_back(std::move(p));
  evaluate();
  return static_cast<PropId>(props_.size() - 1);
}

Status ClipInstance::playProp(PropId id, const PlayOptions& options) {
  if (id >= props_.size() || !props_[id]) return runtimeError(ErrorCode::NotFound, "no prop with id " + std::to_string(id));
  Prop& p = *props_[id];
  const Clip& c = project_->clips[p.slot.clip];
  if (Status s = p.timeline.start(options, c.length, framesPerSecond(c, options)); !s) return s;
  evaluate();
  return {};
}

Status ClipInstance::detachProp(PropId id) {
  if (id >= props_.size() || !props_[id]) return runtimeError(ErrorCode::NotFound, "no prop with id " + std::to_string(id));
  props_[id].reset();
  evaluate();
  return {};
}

const ClipPose* ClipInstance::propPose(PropId id) const {
  if (id >= props_.size() || !props_[id] || props_[id]->anchorPose == kNoIndex) return nullptr;
  return &props_[id]->slot.pose;
}

void ClipInstance::updateProps(double seconds) {
  for (size_t id = 0; id < props_.size(); ++id) {
    Prop* p = props_[id].get();
    if (!p) continue;
    const size_t first = events_.size();
    p->timeline.advance(seconds, seconds, p->slot.cues(), p->slot.clip, events_);
    for (size_t k = first; k < events_.size(); ++k) events_[k].prop = static_cast<PropId>(id);
  }
}

// The anchor is the first node so named that has drawings (reference §9), in the named play.
void ClipInstance::resolveAnchor(Prop& p) {
  if (!current_.slot || p.anchorClip == current_.slot->clip) return;
  const Project& pr = *project_;
  const ClipPose& pose = current_.slot->pose;
  const Clip& c = pr.clips[current_.slot->clip];
  p.anchorClip = current_.slot->clip;
  p.anchorPose = kNoIndex;
  for (Index play = 0; play < c.plays.count && p.anchorPose == kNoIndex; ++play) {
    if (!p.parentPlay.empty() && pr.str(pr.plays[c.plays.first + play].name) != p.parentPlay) continue;
    for (Index i = pose.playNodeOffset(play); i < pose.playNodeOffset(play + 1); ++i) {
      const SkeletonNode& n = pr.nodes[pose.skeletonNodeOf(i)];
      if (!n.inMatte && pose.nodeDrawing(i).count > 0 && pr.str(n.name) == p.anchorName) {
        p.anchorPose = i;
        break;
      }
    }
  }
}

// Evaluates the prop under its anchor's matrix and finds its place: just before the anchor in
// the anchor play's sorted draws, where the anchor is or would be when it shows no drawing.
void ClipInstance::placeProp(Prop& p) {
  resolveAnchor(p);
  if (p.anchorPose == kNoIndex) return;
  const ClipPose& pose = current_.slot->pose;
  const Index a = p.anchorPose;
  const Index play = pose.playOfPose(a);
  const double z = pose.nodes()[a].z;
  p.slot.pose.setRootTransform(pose.nodes()[a].world);
  p.slot.pose.evaluate(p.timeline.frame());

  const auto draws = pose.draws();
  p.splice = draws.size();
  for (size_t k = 0; k < draws.size(); ++k) {
    const DrawItem& d = draws[k];
    const bool after = d.play < play ||
                       (d.play == play && (d.poseIndex == a || z < d.z || (z == d.z && a > d.poseIndex)));
    if (after) {
      p.splice = k;
      break;
    }
  }
  const auto own = p.slot.pose.draws();
  p.firstDraw = own.size();
  p.drawCount = 0;
  for (size_t k = 0; k < own.size(); ++k) {
    if (own[k].play != p.play) continue;
    if (p.drawCount == 0) p.firstDraw = k;
    ++p.drawCount;
  }
}

const DrawData& ClipInstance::drawData() {
  if (drawDataReady_) return drawData_;
  drawDataReady_ = true;
  if (!current_.slot) {
    drawData_.clear();
    return drawData_;
  }
  Slot& main = *current_.slot;
  prepareDrawing(main);
  drawData_.beginFrame();
  size_t next = 0;
  for (Prop* p : propOrder_) {
    main.builder->append(main.pose, next, p->splice - next, drawData_);
    next = p->splice;
    prepareDrawing(p->slot);
    const auto id = static_cast<PropId>(std::find_if(props_.begin(), props_.end(), [&](const auto& q) { return q.get() == p; }) -
                                        props_.begin());
    p->slot.builder->append(p->slot.pose, p->firstDraw, p->drawCount, drawData_, id);
  }
  main.builder->append(main.pose, next, main.pose.draws().size() - next, drawData_);
  drawData_.endFrame();
  return drawData_;
}

}  // namespace hrt
