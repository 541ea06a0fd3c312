// Time of one playing clip: frame rate, range, play modes and the events a step of time crosses.
// ClipInstance uses one per playing clip and prop; it is public for engines that keep their own
// evaluation but want hrt's timing rules (docs/playback.md).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "hrt/export.hpp"
#include "hrt/error.hpp"
#include "hrt/project.hpp"

namespace hrt {

enum class PlayMode : uint8_t {
  Once,       // plays the range once, then holds its end
  Loop,       // starts again at the beginning after each pass
  PingPong,   // forward, then backward, then forward …: each direction is one pass
  Static,     // holds `firstFrame` (1 when 0); time does not move
};

// How a clip is played (after Toon Boom's PlayAnimation / LoopAnimation / PlayFrames /
// PlayStaticFrame, reference §15). A pass plays frames firstFrame … lastFrame, each for
// 1/frameRate seconds: it lasts (lastFrame − firstFrame + 1) / frameRate seconds.
struct PlayOptions {
  PlayMode mode = PlayMode::Loop;
  uint32_t passes = 0;        // Loop, PingPong: passes before the clip ends; 0 = forever
  bool reverse = false;       // the first pass runs backwards
  double firstFrame = 0;      // 1-based; 0: 1
  double lastFrame = 0;       // 0: the clip's last frame (Clip::length)
  double speed = 1;           // multiplies time: clamped to 0 … 1e6 (use `reverse` to go back); NaN: 1
  double frameRate = 0;       // 0: the clip's play@framerate, else the instance's default (24)
  bool wholeFrames = false;   // show whole frames only (floor), as Toon Boom's Unity plugin does
};

enum class EventType : uint8_t {
  ClipStarted,   // a clip began to play (play, queue, crossfade)
  ClipLooped,    // a pass ended and the next one began
  ClipEnded,     // the last pass ended; the clip holds its end frame
  Sound,         // the playhead reached a stage.xml <sound>
  Marker,        // the playhead reached a marker added with addMarker
};

struct PlaybackEvent {
  EventType type;
  Index clip;                 // Project::clips
  double frame;               // the frame at which it happened
  double secondsAgo;          // how long before the end of this update it happened (≥ 0)
  Index prop = kNoIndex;      // events of a prop's own playback: its PropId
  Index sound = kNoIndex;     // Sound: index into Project::sounds
  double soundOffset = 0;     // Sound: seconds into the file to start at (see docs/playback.md)
  uint32_t marker = 0;        // Marker: the id given to addMarker
};

// Something a pass can cross: a sound or a marker at a frame.
struct Cue {
  double frame;
  EventType type;   // Sound or Marker
  Index sound = kNoIndex;
  uint32_t marker = 0;
};

class HRT_API Timeline {
 public:
  // Starts a clip `clipLength` frames long at `framesPerSecond`. Errors: an empty or inverted
  // range, a frame rate that is not positive and finite.
  Status start(const PlayOptions& options, double clipLength, double framesPerSecond);
  // Advances by `seconds` (scaled by the speed) and appends what happened to `out`: ClipStarted
  // on the first advance, then cues reached, ClipLooped and ClipEnded in the order they happened.
  // `cues` must be sorted by frame. Event times are measured back from `updateEnd`, the end of the
  // whole update, with this advance beginning at `updateEnd − seconds`. Returns the seconds left
  // over once the clip ended (what a queued clip gets), else 0.
  double advance(double seconds, double updateEnd, std::span<const Cue> cues, Index clip,
                 std::vector<PlaybackEvent>& out);
  void seek(double frame);          // NaN and ±∞ are ignored
  void setSpeed(double speed);      // clamped to 0 … 1e6; NaN keeps the speed

  double frame() const;          // the frame shown
  double frameRate() const { return fps_; }
  bool ended() const { return ended_; }
  bool started() const { return started_; }
  const PlayOptions& options() const { return options_; }

 private:
  double frameAt(double q, bool backward) const;
  void crossCues(double q0, double q1, double t0, std::span<const Cue> cues, Index clip, double updateEnd,
                 std::vector<PlaybackEvent>& out) const;

  PlayOptions options_{};
  double first_ = 1, last_ = 1, count_ = 1, fps_ = 24;
  double q_ = 0;                 // frames into the current pass, 0 … count_
  uint32_t pass_ = 0;
  bool backward_ = false;        // direction of the current pass
  bool started_ = false;         // ClipStarted reported
  bool ended_ = true;
  bool empty_ = false;           // the clip has no frames (no exposures) and no range was given
};

}  // namespace hrt
