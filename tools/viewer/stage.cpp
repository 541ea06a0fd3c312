// The viewer's stage (stage.hpp): a clip's pose and draw data at a playhead, and props on anchors.
#include "stage.hpp"

#include <algorithm>
#include <cmath>

#include "model/affine.hpp"

namespace hrt::viewer {

namespace {

// Moves draw data by `m`: positions and the GPU-skinning matrices (rest positions stay in the
// prop's own space, which the matrices now map to the stage). Matte UVs are relative, unchanged.
void transformDrawData(DrawData& data, const Affine& m) {
  for (RenderVertex& v : data.vertices) {
    double x, y;
    model::apply(m, v.x, v.y, x, y);
    v.x = static_cast<float>(x);
    v.y = static_cast<float>(y);
  }
  for (Affine& b : data.boneMatrices) b = model::multiply(m, b);
}

}  // namespace

Stage::Stage(std::shared_ptr<const Project> project) : project_(std::move(project)) {
  for (Index c = 0; c < project_->clips.size(); ++c) {
    if (project_->clips[c].kind == ClipKind::Stage) {
      setClip(c);
      break;
    }
  }
}

void Stage::setClip(Index clip) {
  if (clip >= project_->clips.size()) return;
  clip_ = clip;
  skins_.assign(project_->clips[clip].groups.count, kAllSkins);
  rebuildPose();
  // Props follow to the new clip when it has an anchor of the same node.
  for (Prop& p : props_) rebuildProp(p);
  seek(frame_);
  evaluate();
}

void Stage::setResolution(const std::string& resolution) {
  resolution_ = resolution;
  rebuildPose();
  for (Prop& p : props_) rebuildProp(p);
  evaluate();
}

void Stage::setSkin(Index group, int32_t skinId) {
  if (group >= skins_.size()) return;
  skins_[group] = skinId;
  rebuildPose();
  evaluate();
}

int32_t Stage::skin(Index group) const { return group < skins_.size() ? skins_[group] : kAllSkins; }

void Stage::setDrawSettings(const DrawSettings& settings) {
  settings_ = settings;
  rebuildPose();
  for (Prop& p : props_) rebuildProp(p);
  evaluate();
}

void Stage::rebuildPose() {
  if (clip_ == kNoIndex) return;
  pose_ = std::make_unique<ClipPose>(*project_, clip_);
  pose_->setResolution(resolution_);
  for (Index g = 0; g < skins_.size(); ++g) pose_->setSkin(g, skins_[g]);
  builder_ = std::make_unique<DrawDataBuilder>(*pose_, settings_);
}

void Stage::rebuildProp(Prop& p) {
  p.pose = std::make_unique<ClipPose>(*project_, p.propsClip);
  p.pose->setResolution(resolution_);
  p.builder = std::make_unique<DrawDataBuilder>(*p.pose, settings_);
}

double Stage::frameRate() const {
  if (fpsOverride_ > 0) return fpsOverride_;
  const double own = clip_ == kNoIndex ? 0 : project_->clips[clip_].framerate;
  return own > 0 ? own : 24;
}

double Stage::length() const { return clip_ == kNoIndex ? 1 : std::max(1.0f, project_->clips[clip_].length); }

void Stage::seek(double frame) { frame_ = std::clamp(frame, 1.0, length()); }

void Stage::step(int frames) {
  playing_ = false;
  const double len = length();
  double f = std::floor(frame_ + 1e-9) + frames;
  if (f > len) f = mode_ == LoopMode::Once ? len : 1;
  if (f < 1) f = mode_ == LoopMode::Once ? 1 : std::floor(len);
  frame_ = f;
}

void Stage::update(double seconds, std::vector<Index>& sounds) {
  if (!playing_ || clip_ == kNoIndex) return;
  propTime_ += seconds * speed_;
  const double len = length(), end = len + 1;   // a pass shows frames [1, length + 1)
  const double delta = seconds * frameRate() * speed_;
  const Clip& c = project_->clips[clip_];
  // Sounds whose frame lies in (from, to], played forwards.
  auto cross = [&](double from, double to) {
    for (Index s = c.sounds.first; s < c.sounds.end(); ++s) {
      const double t = project_->sounds[s].time;
      if (t > from && t <= to) sounds.push_back(s);
    }
  };
  const bool backward = mode_ == LoopMode::Reverse || (mode_ == LoopMode::PingPong && backward_);
  if (!backward) {
    double f = frame_ + delta;
    cross(frame_, std::min(f, end));
    if (f >= end) {
      if (mode_ == LoopMode::Once) {
        f = len;
        playing_ = false;
      } else if (mode_ == LoopMode::PingPong) {
        f = std::max(1.0, 2 * len - f);
        backward_ = true;
      } else {
        f = 1 + std::fmod(f - 1, len);
        cross(0, f);
      }
    }
    frame_ = f;
  } else {
    double f = frame_ - delta;
    if (f < 1) {
      if (mode_ == LoopMode::PingPong) {
        f = std::min(len, 2 - f);
        backward_ = false;
      } else {
        f = end - std::fmod(1 - f, len);
      }
    }
    frame_ = std::clamp(f, 1.0, len + 0.999);
  }
}

bool Stage::attachProp(Index propsClip, Index anchor) {
  if (clip_ == kNoIndex || propsClip >= project_->clips.size()) return false;
  if (project_->clips[propsClip].kind != ClipKind::Props || anchor >= project_->clips[clip_].anchors.count) return false;
  Prop p;
  p.propsClip = propsClip;
  p.anchor = anchor;
  rebuildProp(p);
  props_.push_back(std::move(p));
  propData_.resize(props_.size());
  evaluate();
  return true;
}

void Stage::detachProps() {
  props_.clear();
  propData_.clear();
}

void Stage::evaluate() {
  if (clip_ == kNoIndex) return;
  pose_->evaluate(frame_);
  builder_->build(*pose_, data_);
  const Clip& c = project_->clips[clip_];
  for (size_t k = 0; k < props_.size(); ++k) {
    Prop& p = props_[k];
    // The anchor's drawn node, by name in the current clip (the prop follows into clips that have
    // one): the prop hangs off its Model matrix, as the demo's authoring script composes it.
    p.anchorFound = false;
    const std::string_view name =
        c.anchors.count == 0 ? std::string_view{} : project_->str(project_->anchors[c.anchors.first + std::min(p.anchor, c.anchors.count - 1)].node);
    for (Index i = 0; i < pose_->nodes().size() && !p.anchorFound && !name.empty(); ++i) {
      if (pose_->nodeDrawing(i).count == 0 || project_->str(project_->nodes[pose_->skeletonNodeOf(i)].name) != name) continue;
      p.anchorMatrix = pose_->nodes()[i].world;
      p.anchorFound = true;
    }
    const Clip& pc = project_->clips[p.propsClip];
    const double fps = pc.framerate > 0 ? pc.framerate : frameRate();
    const double len = std::max(1.0f, pc.length);
    p.pose->evaluate(1 + std::fmod(propTime_ * fps, len));   // props loop on their own time
    p.builder->build(*p.pose, propData_[k]);
    if (!p.anchorFound) propData_[k].clear();
    transformDrawData(propData_[k], p.anchorMatrix);
  }
}

Bounds Stage::clipBounds() {
  Bounds b;
  if (clip_ == kNoIndex) return b;
  DrawData scratch;
  ClipPose pose(*project_, clip_);
  pose.setResolution(resolution_);
  DrawDataBuilder builder(pose, settings_);
  for (double f = 1; f <= length(); f += 1) {
    pose.evaluate(f);
    builder.build(pose, scratch);
    b.add(boundsOf(scratch));
  }
  return b;
}

}  // namespace hrt::viewer
