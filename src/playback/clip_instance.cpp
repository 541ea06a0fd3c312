// A clip instance: which clip plays, its time, the queue, crossfades, skins and events.
#include <algorithm>
#include <cmath>

#include "hrt/playback.hpp"
#include "model/clip_data_cache.hpp"
#include "model/resolution_error.hpp"
#include "playback/instance_parts.hpp"

namespace hrt {

namespace {

// What a null project stands for: no clips, no sheets.
std::shared_ptr<const Project> orEmpty(std::shared_ptr<const Project> project) {
  if (project) return project;
  static const std::shared_ptr<const Project> empty = std::make_shared<const Project>();
  return empty;
}

std::shared_ptr<const std::vector<Cue>> noCues() {
  static const auto none = std::make_shared<const std::vector<Cue>>();
  return none;
}

// The clip's sounds as cues, stably sorted by frame (part of its ClipData).
std::shared_ptr<const std::vector<Cue>> sharedSoundCues(const Project& pr, Index clip) {
  return pr.clipData.get().get<std::vector<Cue>>(ClipPart::SoundCues, clip, {}, [&] {
    auto cues = std::make_shared<std::vector<Cue>>();
    const Clip& c = pr.clips[clip];
    for (Index k = 0; k < c.sounds.count; ++k) {
      cues->push_back({pr.sounds[c.sounds.first + k].time, EventType::Sound, c.sounds.first + k, 0});
    }
    std::stable_sort(cues->begin(), cues->end(), [](const Cue& a, const Cue& b) { return a.frame < b.frame; });
    return cues;
  });
}

}  // namespace

ClipInstance::Slot::Slot(const Project& project, Index clipIndex, bool withSounds)
    : clip(clipIndex), pose(project, clipIndex), soundCues(withSounds ? sharedSoundCues(project, clipIndex) : noCues()) {}

ClipInstance::ClipInstance(std::shared_ptr<const Project> project) : project_(orEmpty(std::move(project))) {
  events_.reserve(32);
}
ClipInstance::~ClipInstance() = default;
ClipInstance::ClipInstance(ClipInstance&&) noexcept = default;
ClipInstance& ClipInstance::operator=(ClipInstance&&) noexcept = default;

static Result<Index> findStageClip(const Project& pr, std::string_view name) {
  const Index clip = pr.findClip(name);
  if (clip == kNoIndex) return runtimeError(ErrorCode::NotFound, "no clip named '" + std::string(name) + "'");
  return clip;
}

Result<ClipInstance::Slot*> ClipInstance::slotFor(Index clip) {
  for (auto& s : slots_) {
    if (s->clip == clip) return s.get();
  }
  slots_.push_back(std::make_unique<Slot>(*project_, clip, true));
  Slot& s = *slots_.back();
  configure(s);
  rebuildCues(s);
  return &s;
}

// Resolution and skins chosen by name, applied to one clip's pose.
void ClipInstance::configure(Slot& slot) const {
  const Project& pr = *project_;
  const Clip& c = pr.clips[slot.clip];
  slot.pose.setResolution(resolution_);
  for (Index g = 0; g < c.groups.count; ++g) {
    int32_t skinId = kAllSkins;
    const std::string_view group = pr.str(pr.groups[c.groups.first + g].name);
    for (const auto& [groupName, skinName] : skins_) {
      if (groupName != group) continue;
      for (Index k = 0; k < c.skins.count; ++k) {
        if (pr.str(pr.skins[c.skins.first + k].name) == skinName) skinId = pr.skins[c.skins.first + k].id;
      }
    }
    slot.pose.setSkin(g, skinId);
  }
  slot.builder.reset();   // bone weights depend on resolution and skins
}

// The clip's shared sound cues serve until this instance adds markers to it; then it keeps a table
// of its own with both (sounds first among equal frames, as they always were).
void ClipInstance::rebuildCues(Slot& slot) const {
  slot.ownCues.clear();
  const bool marked = std::any_of(markers_.begin(), markers_.end(), [&](const Marker& m) { return m.clip == slot.clip; });
  if (!marked) return;
  slot.ownCues.assign(slot.soundCues->begin(), slot.soundCues->end());
  for (const Marker& m : markers_) {
    if (m.clip == slot.clip) slot.ownCues.push_back({m.frame, EventType::Marker, kNoIndex, m.id});
  }
  std::stable_sort(slot.ownCues.begin(), slot.ownCues.end(), [](const Cue& a, const Cue& b) { return a.frame < b.frame; });
}

double ClipInstance::framesPerSecond(const Clip& clip, const PlayOptions& options) const {
  if (options.frameRate != 0) return options.frameRate;   // NaN and negative rates: Timeline::start says so
  if (clip.framerate > 0) return clip.framerate;
  return defaultFrameRate_;
}

Status ClipInstance::start(Playing& playing, Index clip, const PlayOptions& options) {
  const Project& pr = *project_;
  if (clip >= pr.clips.size()) return runtimeError(ErrorCode::NotFound, "clip index " + std::to_string(clip) + " does not exist");
  const Clip& c = pr.clips[clip];
  if (c.kind != ClipKind::Stage) {
    return runtimeError(ErrorCode::InvalidArgument, "'" + std::string(pr.str(c.name)) + "' is a props clip: attach it with attachProp");
  }
  Timeline timeline;
  if (Status s = timeline.start(options, c.length, framesPerSecond(c, options)); !s) {
    return runtimeError(s.error().code, "cannot play '" + std::string(pr.str(c.name)) + "': " + s.error().message);
  }
  auto slot = slotFor(clip);
  playing.slot = slot.value();
  playing.timeline = timeline;
  return {};
}

// The draw-data builder of a slot: its skin plans and weights are the clip's ClipData.
void ClipInstance::prepareDrawing(Slot& slot) {
  if (!slot.builder) slot.builder = std::make_unique<DrawDataBuilder>(slot.pose, drawSettings_);
}

Status ClipInstance::prepare(std::string_view clip) {
  auto c = findStageClip(*project_, clip);
  if (!c) return c.error();
  if (project_->clips[c.value()].kind != ClipKind::Stage) {
    return runtimeError(ErrorCode::InvalidArgument, "'" + std::string(clip) + "' is a props clip: attach it with attachProp");
  }
  auto slot = slotFor(c.value());
  prepareDrawing(*slot.value());
  return {};
}

Status ClipInstance::play(std::string_view clip, const PlayOptions& options) {
  auto c = findStageClip(*project_, clip);
  if (!c) return c.error();
  return play(c.value(), options);
}

Status ClipInstance::play(Index clip, const PlayOptions& options) {
  Playing next;
  if (Status s = start(next, clip, options); !s) return s;
  current_ = next;
  queue_.clear();
  fade_.active = false;
  evaluate();
  return {};
}

Status ClipInstance::queue(std::string_view clip, const PlayOptions& options) {
  auto c = findStageClip(*project_, clip);
  if (!c) return c.error();
  if (!current_.slot) return play(c.value(), options);
  Playing check;   // reports a bad clip or range now rather than when it comes up
  if (Status s = start(check, c.value(), options); !s) return s;
  queue_.push_back({c.value(), options});
  return {};
}

void ClipInstance::clearQueue() { queue_.clear(); }

Status ClipInstance::crossfade(std::string_view clip, double seconds, const PlayOptions& options) {
  auto c = findStageClip(*project_, clip);
  if (!c) return c.error();
  // 0 × ∞ and NaN / NaN would make every matrix NaN: only a finite fade is one.
  if (!std::isfinite(seconds)) {
    return runtimeError(ErrorCode::InvalidArgument, "crossfade to '" + std::string(clip) + "': " + std::to_string(seconds) +
                                " is not a finite number of seconds");
  }
  if (!current_.slot || seconds <= 0) return play(c.value(), options);
  Playing next;
  if (Status s = start(next, c.value(), options); !s) return s;
  if (!next.slot->pose.canBlendWith(current_.slot->pose)) {
    return runtimeError(ErrorCode::State,
                     "cannot crossfade from '" + std::string(project_->clipName(current_.slot->clip)) +
                         "' to '" + std::string(clip) + "': their plays use different skeletons or sheets");
  }
  // A crossfade started during another one starts from the clip being faded to.
  fade_.from = current_;
  fade_.active = true;
  fade_.elapsed = 0;
  fade_.duration = seconds;
  current_ = next;
  evaluate();
  return {};
}

void ClipInstance::seek(double frame) {
  if (!current_.slot) return;
  current_.timeline.seek(frame);
  evaluate();
}

void ClipInstance::setSpeed(double speed) {
  if (current_.slot) current_.timeline.setSpeed(speed);
}

void ClipInstance::setPaused(bool paused) { paused_ = paused; }

void ClipInstance::setDefaultFrameRate(double fps) {
  if (std::isfinite(fps) && fps > 0) defaultFrameRate_ = fps;
}

// Events of the clip, its fade-out and its props interleave: order them by time, keeping the
// order of simultaneous ones (insertion sort: few events, no allocation).
void ClipInstance::sortEvents() {
  for (size_t i = 1; i < events_.size(); ++i) {
    const PlaybackEvent e = events_[i];
    size_t j = i;
    for (; j > 0 && events_[j - 1].secondsAgo < e.secondsAgo; --j) events_[j] = events_[j - 1];
    events_[j] = e;
  }
}

std::span<const PlaybackEvent> ClipInstance::update(double seconds) {
  events_.clear();
  drawDataReady_ = false;
  if (!current_.slot) return {};
  const double dt = paused_ || !std::isfinite(seconds) || seconds < 0 ? 0 : seconds;
  double left = current_.timeline.advance(dt, dt, current_.slot->cues(), current_.slot->clip, events_);
  while (current_.timeline.ended() && !queue_.empty()) {
    const Queued q = queue_.front();
    queue_.erase(queue_.begin());
    Playing next;
    if (!start(next, q.clip, q.options)) continue;   // validated when queued
    current_ = next;
    // A fade still under way goes on into the queued clip only if the two can blend.
    if (fade_.active && !current_.slot->pose.canBlendWith(fade_.from.slot->pose)) fade_.active = false;
    left = current_.timeline.advance(left, dt, current_.slot->cues(), current_.slot->clip, events_);
  }
  if (fade_.active) {
    fade_.from.timeline.advance(dt, dt, fade_.from.slot->cues(), fade_.from.slot->clip, events_);
    fade_.elapsed += dt;
    if (fade_.elapsed >= fade_.duration) fade_.active = false;
  }
  updateProps(dt);
  sortEvents();
  evaluate();
  return events_;
}

void ClipInstance::evaluate() {
  if (!current_.slot) return;
  ClipPose& pose = current_.slot->pose;
  if (fade_.active) {
    pose.evaluateBlended(current_.timeline.frame(), fade_.from.slot->pose, fade_.from.timeline.frame(),
                         fade_.elapsed / fade_.duration);
  } else {
    pose.evaluate(current_.timeline.frame());
  }
  drawDataReady_ = false;
  propOrder_.clear();
  for (auto& p : props_) {
    if (!p) continue;
    placeProp(*p);
    if (p->anchorPose != kNoIndex) propOrder_.push_back(p.get());
  }
  // By place in the draw list, attachment order among equals (insertion sort: no allocation).
  for (size_t i = 1; i < propOrder_.size(); ++i) {
    Prop* p = propOrder_[i];
    size_t j = i;
    for (; j > 0 && propOrder_[j - 1]->splice > p->splice; --j) propOrder_[j] = propOrder_[j - 1];
    propOrder_[j] = p;
  }
}

Index ClipInstance::clip() const { return current_.slot ? current_.slot->clip : kNoIndex; }
double ClipInstance::frame() const { return current_.slot ? current_.timeline.frame() : 0; }
double ClipInstance::frameRate() const { return current_.slot ? current_.timeline.frameRate() : defaultFrameRate_; }
bool ClipInstance::playing() const { return current_.slot && !current_.timeline.ended(); }
const ClipPose& ClipInstance::pose() const { return current_.slot->pose; }

void ClipInstance::addMarker(Index clip, double frame, uint32_t id) {
  if (!std::isfinite(frame) || clip >= project_->clips.size()) return;   // could never be reached
  markers_.push_back({clip, frame, id});
  for (auto& s : slots_) {
    if (s->clip == clip) rebuildCues(*s);
  }
}

void ClipInstance::clearMarkers() {
  markers_.clear();
  for (auto& s : slots_) rebuildCues(*s);
}

Status ClipInstance::setResolution(std::string_view resolution) {
  if (!project_->hasResolution(resolution)) return unknownResolution(*project_, resolution);
  resolution_ = resolution;
  for (auto& s : slots_) configure(*s);
  for (auto& p : props_) {
    if (p) configure(p->slot);
  }
  evaluate();
  return {};
}

Status ClipInstance::setSkin(std::string_view group, std::string_view skin) {
  const Project& pr = *project_;
  const bool groupKnown = std::any_of(pr.groups.begin(), pr.groups.end(), [&](const Group& g) { return pr.str(g.name) == group; });
  if (!groupKnown) return runtimeError(ErrorCode::NotFound, "no skin group named '" + std::string(group) + "'");
  const bool skinKnown = skin.empty() || std::any_of(pr.skins.begin(), pr.skins.end(), [&](const Skin& k) { return pr.str(k.name) == skin; });
  if (!skinKnown) return runtimeError(ErrorCode::NotFound, "no skin named '" + std::string(skin) + "'");
  std::erase_if(skins_, [&](const auto& e) { return e.first == group; });
  if (!skin.empty()) skins_.emplace_back(group, skin);
  for (auto& s : slots_) configure(*s);
  for (auto& p : props_) {
    if (p) configure(p->slot);
  }
  evaluate();
  return {};
}

void ClipInstance::setDrawSettings(const DrawSettings& settings) {
  drawSettings_ = settings;
  for (auto& s : slots_) s->builder.reset();
  for (auto& p : props_) {
    if (p) p->slot.builder.reset();
  }
  drawDataReady_ = false;
}

Locator ClipInstance::locator(std::string_view node) const {
  if (!current_.slot) return {};
  return current_.slot->pose.locator(node);
}

std::span<const Anchor> ClipInstance::anchors() const {
  if (!current_.slot) return {};
  const Range r = project_->clips[current_.slot->clip].anchors;
  return project_->anchors.span().subspan(r.first, r.count);
}

std::span<const Meta> ClipInstance::metadata() const {
  if (!current_.slot) return {};
  const Range r = project_->clips[current_.slot->clip].metas;
  return project_->metas.span().subspan(r.first, r.count);
}

std::string_view ClipInstance::metaValue(std::string_view name, std::string_view node) const {
  for (const Meta& m : metadata()) {
    if (project_->str(m.name) == name && (node.empty() || project_->str(m.node) == node)) return project_->str(m.value);
  }
  return {};
}

size_t ClipInstance::memoryBytes() const {
  auto slotBytes = [](const Slot& s) {
    return sizeof(Slot) - sizeof(ClipPose) + s.pose.instanceBytes() + s.ownCues.capacity() * sizeof(Cue);
  };
  size_t bytes = sizeof(*this) + slots_.capacity() * sizeof(slots_[0]) + props_.capacity() * sizeof(props_[0]) +
                 propOrder_.capacity() * sizeof(Prop*) + queue_.capacity() * sizeof(Queued) +
                 events_.capacity() * sizeof(PlaybackEvent) + markers_.capacity() * sizeof(Marker) +
                 resolution_.capacity() + skins_.capacity() * sizeof(skins_[0]);
  for (const auto& s : slots_) bytes += slotBytes(*s);
  for (const auto& p : props_) {
    if (p) bytes += sizeof(Prop) - sizeof(Slot) + slotBytes(p->slot) + p->anchorName.capacity() + p->parentPlay.capacity();
  }
  return bytes;
}

}  // namespace hrt
