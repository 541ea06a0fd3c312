// The viewer's stage (stage.hpp): a ClipInstance and the viewer's choices for it. Every change
// goes through the playback layer, which evaluates the frame itself; time moves only in update(),
// so no event (a sound at frame 1, say) is consumed anywhere else.
#include "stage.hpp"

#include <algorithm>
#include <cmath>

#include "render_framing.hpp"

namespace hrt::viewer {

Stage::Stage(std::shared_ptr<const Project> project) : project_(std::move(project)), instance_(project_) {
  instance_.setPaused(true);
  for (Index c = 0; c < project_->clips.size(); ++c) {
    if (project_->clips[c].kind == ClipKind::Stage) {
      setClip(c);
      break;
    }
  }
}

PlayOptions Stage::options() const {
  PlayOptions o;
  o.mode = mode_ == LoopMode::Once ? PlayMode::Once : mode_ == LoopMode::PingPong ? PlayMode::PingPong : PlayMode::Loop;
  // Reverse is a loop whose first pass runs backwards; a loop never turns, so every pass does.
  o.reverse = mode_ == LoopMode::Reverse;
  o.speed = speed_;
  o.frameRate = fps_;
  return o;
}

void Stage::restart(double frame) {
  if (clip_ == kNoIndex || !instance_.play(clip_, options())) return;
  instance_.seek(std::clamp(frame, 1.0, length()));
}

std::string Stage::setClip(Index clip, double fadeSeconds) {
  if (clip >= project_->clips.size() || project_->clips[clip].kind != ClipKind::Stage) return "not a stage clip";
  if (fadeSeconds > 0 && clip_ != kNoIndex && clip != clip_) {
    // Refused when the clips do not share skeletons and sheets: then the switch is outright.
    if (instance_.crossfade(project_->clipName(clip), fadeSeconds, options())) {
      clip_ = clip;
      syncSkins();
      return {};
    }
  }
  const double frame = this->frame();
  clip_ = clip;
  restart(frame);
  syncSkins();
  return instance_.clip() == clip ? std::string() : "cannot play the clip";
}

void Stage::syncSkins() {
  const Clip& c = project_->clips[clip_];
  skins_.assign(c.groups.count, kAllSkins);
  for (Index g = 0; g < c.groups.count; ++g) {
    const std::string_view name = project_->str(project_->groups[c.groups.first + g].name);
    for (const auto& [group, skin] : skinByGroup_) {
      if (group == name) skins_[g] = skin;
    }
  }
}

Status Stage::setResolution(const std::string& resolution) {
  if (Status s = instance_.setResolution(resolution); !s) return s;
  resolution_ = resolution;
  return {};
}

void Stage::setSkin(Index group, int32_t skinId) {
  if (group >= skins_.size()) return;
  const Clip& c = project_->clips[clip_];
  std::string_view skinName;   // "" shows every skin again
  for (Index s = c.skins.first; s < c.skins.end(); ++s) {
    if (project_->skins[s].id == skinId) skinName = project_->str(project_->skins[s].name);
  }
  const std::string groupName(project_->str(project_->groups[c.groups.first + group].name));
  if (!instance_.setSkin(groupName, skinName)) return;
  std::erase_if(skinByGroup_, [&](const auto& e) { return e.first == groupName; });
  if (!skinName.empty()) skinByGroup_.emplace_back(groupName, skinId);
  skins_[group] = skinName.empty() ? kAllSkins : skinId;
}

Status Stage::setSkin(std::string_view group, std::string_view skin) {
  if (clip_ == kNoIndex) return runtimeError(ErrorCode::State, "no clip is shown");
  const Clip& c = project_->clips[clip_];
  for (Index g = 0; g < c.groups.count; ++g) {
    if (project_->str(project_->groups[c.groups.first + g].name) != group) continue;
    for (Index s = c.skins.first; s < c.skins.end(); ++s) {
      if (project_->str(project_->skins[s].name) == skin) {
        setSkin(g, project_->skins[s].id);
        return {};
      }
    }
    return runtimeError(ErrorCode::NotFound, "skin group '" + std::string(group) + "' has no skin '" + std::string(skin) + "'");
  }
  return runtimeError(ErrorCode::NotFound, "clip '" + std::string(project_->str(c.name)) + "' has no skin group '" + std::string(group) + "'");
}

int32_t Stage::skin(Index group) const { return group < skins_.size() ? skins_[group] : kAllSkins; }

void Stage::setDrawSettings(const DrawSettings& settings) {
  settings_ = settings;
  instance_.setDrawSettings(settings);
}

void Stage::setPlaying(bool playing) {
  if (clip_ == kNoIndex) return;
  // A clip played once holds its end: playing it again starts it over.
  if (playing && !instance_.playing()) restart(1);
  instance_.setPaused(!playing);
}

void Stage::setMode(LoopMode mode) {
  mode_ = mode;
  restart(frame());
}

void Stage::setSpeed(double speed) {
  speed_ = std::max(0.0, speed);
  instance_.setSpeed(speed_);
}

void Stage::setFrameRate(double fps) {
  fps_ = std::max(0.0, fps);
  restart(frame());
}

double Stage::length() const { return clip_ == kNoIndex ? 1 : std::max(1.0f, project_->clips[clip_].length); }

void Stage::update(double seconds, std::vector<SoundCue>& sounds) {
  if (clip_ == kNoIndex) return;
  for (const PlaybackEvent& e : instance_.update(seconds)) {
    if (e.type == EventType::Sound) sounds.push_back({e.sound, e.soundOffset});
  }
}

void Stage::seek(double frame) {
  if (clip_ != kNoIndex) instance_.seek(std::clamp(frame, 1.0, length()));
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
  PlayOptions loop;   // each prop loops on its own time, at its clip's frame rate
  loop.mode = PlayMode::Loop;
  for (Index k = 0; k < pc.plays.count; ++k) {
    Result<PropId> id = instance_.attachProp(project_->str(pc.name), project_->str(project_->plays[pc.plays.first + k].name),
                                             project_->str(a.node), project_->str(a.play));
    if (!id) return id.error().message;
    if (Status s = instance_.playProp(*id, loop); !s) return s.error().message;
    props_.push_back(*id);
  }
  return {};
}

void Stage::detachProps() {
  for (PropId id : props_) instance_.detachProp(id);
  props_.clear();
}

std::vector<const ClipPose*> Stage::propPoses() const {
  std::vector<const ClipPose*> out;
  for (PropId id : props_) {
    if (const ClipPose* p = instance_.propPose(id)) out.push_back(p);
  }
  return out;
}

Bounds Stage::clipBounds() const {
  if (clip_ == kNoIndex) return Bounds{};
  // The pixels drawn, as hrt render frames them, not the sprites' transparent padding.
  ClipPose pose = instance_.pose();
  tools::ClipTextures textures;
  if (!tools::loadClipTextures(pose, textures)) return hrt::clipBounds(*project_, clip_, resolution_, settings_);
  DrawDataBuilder builder(pose, settings_);
  DrawData scratch;
  return tools::drawnBounds(pose, builder, scratch, &textures.rasterizer);
}

}  // namespace hrt::viewer
