// Time → frame and the events a step crosses (docs/playback.md has the rules).
#include "hrt/timeline.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace hrt {

namespace {

// A fractional frame never reaches the end of the range's last exposure, so the last drawing
// stays visible (exposures are half-open, reference §1).
constexpr double kEndEpsilon = 1.0 / 4096.0;

// A step that crosses more passes than this (a huge or stalled time step) skips whole passes
// without reporting their events: it would otherwise flood the event list.
constexpr double kMaxPassesPerStep = 256;

// Speeds are clamped to 0 … this (a million times real time skips whole passes anyway).
constexpr double kMaxSpeed = 1.0e6;

// NaN keeps `current`; ±∞ and everything else are clamped to 0 … kMaxSpeed.
double clampSpeed(double speed, double current) {
  if (std::isnan(speed)) return current;
  return std::clamp(speed, 0.0, kMaxSpeed);
}

}  // namespace

Status Timeline::start(const PlayOptions& options, double clipLength, double framesPerSecond) {
  const double first = options.firstFrame == 0 ? 1 : options.firstFrame;
  const double last = options.lastFrame == 0 ? std::max(clipLength, 1.0) : options.lastFrame;
  if (!std::isfinite(first) || !std::isfinite(last) || first < 1 || last < first) {
    return runtimeError(ErrorCode::InvalidArgument,
                     "frame range " + std::to_string(first) + " … " + std::to_string(last) +
                         " is empty or starts before frame 1");
  }
  if (!std::isfinite(framesPerSecond) || framesPerSecond <= 0) {
    return runtimeError(ErrorCode::InvalidArgument, "frame rate " + std::to_string(framesPerSecond) + " is not a positive finite number");
  }
  options_ = options;
  options_.speed = clampSpeed(options.speed, 1.0);
  // A clip with no exposures has no frames: it shows frame 1 and never loops (docs/playback.md).
  empty_ = !(clipLength > 0) && options.lastFrame == 0;
  first_ = first;
  last_ = last;
  count_ = last - first + 1;
  fps_ = framesPerSecond;
  q_ = 0;
  pass_ = 0;
  backward_ = options.reverse;
  started_ = false;
  ended_ = false;
  return {};
}

void Timeline::setSpeed(double speed) { options_.speed = clampSpeed(speed, options_.speed); }

void Timeline::seek(double frame) {
  if (!std::isfinite(frame)) return;
  const double f = std::clamp(frame, first_, last_ + 1);
  q_ = std::clamp(backward_ ? last_ + 1 - f : f - first_, 0.0, count_);
  if (ended_ && q_ < count_) ended_ = false;
}

double Timeline::frameAt(double q, bool backward) const {
  if (options_.mode == PlayMode::Static) return first_;
  if (options_.wholeFrames) {   // backward, frame last − k shows while q is in [k, k + 1)
    const double whole = backward ? std::floor(last_ - std::floor(q)) : std::floor(first_ + q);
    return std::clamp(whole, first_, last_);
  }
  return std::clamp(backward ? last_ + 1 - q : first_ + q, first_, last_ + 1 - kEndEpsilon);
}

double Timeline::frame() const { return frameAt(q_, backward_); }

// Cues whose frame begins to show within [q0, q1) of the current pass. Forward, frame T shows
// from q = T − first; backward, from q = last − T (the mirror image). Sounds that begin before
// the range start with the pass, part-way through (soundOffset); backward they do not play.
void Timeline::crossCues(double q0, double q1, double t0, std::span<const Cue> cues, Index clip, double updateEnd,
                         std::vector<PlaybackEvent>& out) const {
  const double rate = fps_ * options_.speed;
  auto emit = [&](const Cue& c, double q, double offset) {
    PlaybackEvent e{};
    e.type = c.type;
    e.clip = clip;
    e.frame = c.frame;
    e.secondsAgo = std::max(0.0, updateEnd - (t0 + (q - q0) / rate));
    e.sound = c.sound;
    e.soundOffset = offset;
    e.marker = c.marker;
    out.push_back(e);
  };
  if (!backward_) {
    for (const Cue& c : cues) {
      if (c.frame >= last_ + 1) break;
      if (c.frame < first_) {
        if (c.type == EventType::Sound && q0 == 0) emit(c, 0, (first_ - c.frame) / fps_);
        continue;
      }
      const double q = c.frame - first_;
      if (q >= q0 && q < q1) emit(c, q, 0);
    }
  } else {
    for (size_t k = cues.size(); k-- > 0;) {
      const Cue& c = cues[k];
      if (c.frame < first_) break;
      if (c.frame >= last_ + 1) continue;
      const double q = std::max(0.0, last_ - c.frame);
      if (q >= q0 && q < q1) emit(c, q, 0);
    }
  }
}

double Timeline::advance(double seconds, double updateEnd, std::span<const Cue> cues, Index clip,
                         std::vector<PlaybackEvent>& out) {
  if (!std::isfinite(seconds) || seconds < 0) seconds = 0;
  double t = updateEnd - seconds;   // time within the update
  auto boundary = [&](EventType type) {
    PlaybackEvent e{};
    e.type = type;
    e.clip = clip;
    e.frame = frame();
    e.secondsAgo = std::max(0.0, updateEnd - t);
    out.push_back(e);
  };
  if (!started_) {
    started_ = true;
    boundary(EventType::ClipStarted);
  }
  if (ended_ || options_.mode == PlayMode::Static || options_.speed == 0) return 0;
  const bool finite = options_.mode == PlayMode::Once || options_.passes != 0;
  if (empty_) {   // nothing to play: a finite clip ends at once, an endless one just holds
    if (!finite) return 0;
    ended_ = true;
    boundary(EventType::ClipEnded);
    return seconds;
  }

  const double rate = fps_ * options_.speed;
  // A huge step at a huge rate overflows: it is then as many frames as a double holds, all but
  // the last passes skipped below.
  double frames = std::min(seconds * rate, std::numeric_limits<double>::max());
  if (!(frames >= 0)) frames = 0;   // 0 × ∞
  const uint32_t passes = options_.mode == PlayMode::Once ? 1 : options_.passes;
  while (frames > 0) {
    if (frames > kMaxPassesPerStep * count_ && q_ == 0) {
      // Skip whole passes (an even number, so ping-pong keeps its direction) without events.
      double skip = std::floor(frames / count_) - 2;
      if (finite) skip = std::min(skip, double(passes - pass_) - 1);   // the last pass ends normally
      if (options_.mode == PlayMode::PingPong) skip -= std::fmod(skip, 2.0);
      if (skip > 0) {
        if (finite) pass_ += static_cast<uint32_t>(skip);
        frames -= skip * count_;
        t += skip * count_ / rate;
      }
    }
    const double step = std::min(frames, count_ - q_);
    crossCues(q_, q_ + step, t, cues, clip, updateEnd, out);
    q_ += step;
    frames -= step;
    t += step / rate;
    if (q_ < count_) break;
    ++pass_;
    if (finite && pass_ >= passes) {
      ended_ = true;
      boundary(EventType::ClipEnded);
      return frames / rate;
    }
    q_ = 0;
    if (options_.mode == PlayMode::PingPong) backward_ = !backward_;
    boundary(EventType::ClipLooped);
  }
  return 0;
}

}  // namespace hrt
