// The viewer's stage (stage.hpp): a ClipInstance and the viewer's choices for it.
#include "stage.hpp"

#include <algorithm>
#include <cmath>

namespace hrt::viewer {

Stage::Stage(std::shared_ptr<const Project> project) : project_(std::move(project)), instance_(*project_) {
  for (Index c = 0; c < project_->clips.size(); ++c) {
    if (project_->clips[c].kind == ClipKind::Stage) {
      setClip(c);
      break;
    }
  }
  instance_.setPaused(true);
}

PlayOptions Stage::options() const {
  PlayOptions o;
  o.mode = mode_ == LoopMode::Once ? PlayMode::Once : mode_ == LoopMode::PingPong ? PlayMode::PingPong : PlayMode::Loop;
  o.reverse = mode_ == LoopMode::Reverse;
  o.speed = speed_;
  o.frameRate = fps_;
  return o;
}

void Stage::restart(double frame) {
  if (clip_ == kNoIndex) return;
  if (!instance_.play(clip_, options())) return;
  instance_.seek(std::clamp(frame, 1.0, length()));
  instance_.update(0);   // evaluates the frame; what a zero step reports is of no interest here
}

std::string Stage::setClip(Index clip, double fadeSeconds) {
  if (clip >= project_->clips.size() || project_->clips[clip].kind != ClipKind::Stage) return "not a stage clip";
  const double frame = this->frame();
  const bool fade = fadeSeconds > 0 && clip_ != kNoIndex && clip != clip_;
  if (fade) {
    Status s = instance_.crossfade(project_->str(project_->clips[clip].name), fadeSeconds, options());
    if (!s) return s.error().message;
    clip_ = clip;
    instance_.update(0);
  } else {
    clip_ = clip;
    restart(frame);
  }
  skins_.assign(project_->clips[clip].groups.count, kAllSkins);
  return {};
}

void Stage::setResolution(const std::string& resolution) {
  resolution_ = resolution;
  instance_.setResolution(resolution);
  instance_.update(0);
}

void Stage::setSkin(Index group, int32_t skinId) {
  if (group >= skins_.size()) return;
  const Clip& c = project_->clips[clip_];
  std::string_view skinName;   // "" shows every skin again
  for (Index s = c.skins.first; s < c.skins.end(); ++s) {
    if (project_->skins[s].id == skinId) skinName = project_->str(project_->skins[s].name);
  }
  if (instance_.setSkin(project_->str(project_->groups[c.groups.first + group].name), skinName)) skins_[group] = skinId;
  instance_.update(0);
}

int32_t Stage::skin(Index group) const { return group < skins_.size() ? skins_[group] : kAllSkins; }

void Stage::setDrawSettings(const DrawSettings& settings) {
  settings_ = settings;
  instance_.setDrawSettings(settings);
  instance_.update(0);
}

void Stage::setPlaying(bool playing) {
  if (clip_ == kNoIndex) return;
  // A clip played once holds its end: playing it again starts it over.
  if (playing && !instance_.playing()) restart(1);
  instance_.setPaused(!playing);
}

void Stage::setMode(LoopMode mode) {
  mode_ = mode;
  const bool wasPlaying = playing();
  restart(frame());
  instance_.setPaused(!wasPlaying);
}

void Stage::setSpeed(double speed) {
  speed_ = speed < 0 ? 0 : speed;
  instance_.setSpeed(speed_);
}

void Stage::setFrameRate(double fps) {
  fps_ = fps;
  const bool wasPlaying = playing();
  restart(frame());
  instance_.setPaused(!wasPlaying);
}

double Stage::length() const { return clip_ == kNoIndex ? 1 : std::max(1.0f, project_->clips[clip_].length); }

void Stage::update(double seconds, std::vector<SoundCue>& sounds) {
  if (clip_ == kNoIndex) return;
  for (const PlaybackEvent& e : instance_.update(seconds)) {
    if (e.type == EventType::Sound) sounds.push_back({e.sound, e.soundOffset});
  }
}

void Stage::seek(double frame) {
  if (clip_ == kNoIndex) return;
  instance_.seek(std::clamp(frame, 1.0, length()));
  instance_.update(0);
}

void Stage::step(int frames) {
  if (clip_ == kNoIndex) return;
  instance_.setPaused(true);
  const double len = length();
  double f = std::floor(frame() + 1e-9) + frames;
  if (f > len) f = mode_ == LoopMode::Once ? len : 1;
  if (f < 1) f = mode_ == LoopMode::Once ? 1 : std::floor(len);
  seek(f);
}

std::string Stage::attachProp(Index propsClip, Index anchor) {
  if (clip_ == kNoIndex || propsClip >= project_->clips.size()) return "no such clip";
  const Clip& pc = project_->clips[propsClip];
  const Clip& c = project_->clips[clip_];
  if (pc.kind != ClipKind::Props) return "not a props clip";
  if (anchor >= c.anchors.count) return "no such anchor";
  const Anchor& a = project_->anchors[c.anchors.first + anchor];
  for (Index k = 0; k < pc.plays.count; ++k) {
    Result<PropId> id = instance_.attachProp(project_->str(pc.name), project_->str(project_->plays[pc.plays.first + k].name),
                                             project_->str(a.node), project_->str(a.play));
    if (!id) return id.error().message;
    PlayOptions loop;
    loop.mode = PlayMode::Loop;
    instance_.playProp(*id, loop);
    props_.push_back(*id);
  }
  instance_.update(0);
  return {};
}

void Stage::detachProps() {
  for (PropId id : props_) instance_.detachProp(id);
  props_.clear();
  instance_.update(0);
}

std::vector<const ClipPose*> Stage::propPoses() const {
  std::vector<const ClipPose*> out;
  for (PropId id : props_) {
    if (const ClipPose* p = instance_.propPose(id)) out.push_back(p);
  }
  return out;
}

Bounds Stage::clipBounds() const {
  return clip_ == kNoIndex ? Bounds{} : hrt::clipBounds(*project_, clip_, resolution_, settings_);
}

}  // namespace hrt::viewer
