// What the viewer shows: one hrt::ClipInstance (playback/) over the loaded project — the stage
// clip at its playhead, props on anchors, skins, resolution — plus what the panels need to show
// the choices made (mode, speed, frame rate, skin per group, attached props).
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "hrt/playback.hpp"

namespace hrt::viewer {

enum class LoopMode { Once, Loop, PingPong, Reverse };

class Stage {
 public:
  // Shows the project's first stage clip, paused at frame 1.
  explicit Stage(std::shared_ptr<const Project> project);

  const Project& project() const { return *project_; }
  // Shows a stage clip (props clips are attached, not shown alone), keeping the frame where it
  // can, the mode, speed, resolution and skins. With fadeSeconds > 0 it crossfades from frame 1
  // of the new clip when the two clips can blend, and switches outright when they cannot.
  // Returns the error the playback layer gave, or "".
  std::string setClip(Index clip, double fadeSeconds = 0);
  Index clip() const { return clip_; }
  bool crossfading() const { return instance_.crossfading(); }
  Status setResolution(const std::string& resolution);   // an unknown name keeps the current one
  const std::string& resolution() const { return resolution_; }
  // Skin of a skin group of the current clip (clip-relative group index), or kAllSkins. The
  // choice is kept by group name, so it holds in every clip that has the group (as in playback/).
  void setSkin(Index group, int32_t skinId);
  // By the names stage.xml gives (hrt-viewer --skin GROUP=SKIN); an error for names the current
  // clip does not have.
  Status setSkin(std::string_view group, std::string_view skin);
  const DrawSettings& drawSettings() const { return settings_; }
  int32_t skin(Index group) const;
  void setDrawSettings(const DrawSettings& settings);

  // ---- time ---------------------------------------------------------------------------------
  void setPlaying(bool playing);
  bool playing() const { return clip_ != kNoIndex && !instance_.paused() && instance_.playing(); }
  // Mode and frame rate restart the clip at its frame (the playback layer takes them when a clip
  // starts), which ends a crossfade under way.
  void setMode(LoopMode mode);
  LoopMode mode() const { return mode_; }
  void setSpeed(double speed);
  double speed() const { return speed_; }
  void setFrameRate(double fps);   // 0: the clip's (the instance's default, 24, when it has none)
  double frameRate() const { return clip_ == kNoIndex ? 24 : instance_.frameRate(); }
  // Advances by `seconds` (nothing moves while paused) and evaluates; the sounds reached by the
  // clip and its props are appended to `sounds` with the seconds into the file to start at.
  struct SoundCue {
    Index sound;
    double offset;
  };
  void update(double seconds, std::vector<SoundCue>& sounds);
  void seek(double frame);   // clamped to 1 … length
  void step(int frames);     // pauses, moves by whole frames (wrapping unless the mode is once)
  double frame() const { return clip_ == kNoIndex ? 1 : instance_.frame(); }
  double length() const;

  // ---- props --------------------------------------------------------------------------------
  // Attaches every prop of props clip `propsClip` to anchor `anchor` (index into the current
  // clip's anchors), each looping on its own time. Returns the error, or "".
  std::string attachProp(Index propsClip, Index anchor);
  void detachProps();
  size_t propCount() const { return props_.size(); }
  // Poses of the attached props that show in the current clip (for their textures).
  std::vector<const ClipPose*> propPoses() const;

  // ---- drawing ------------------------------------------------------------------------------
  const ClipPose& pose() const { return instance_.pose(); }
  const DrawData& drawData() { return instance_.drawData(); }   // props spliced in
  Bounds clipBounds() const;   // of the pixels every frame of the clip draws, for framing the view

 private:
  PlayOptions options() const;
  // Plays the clip again with the current options at `frame`, keeping paused or playing: the
  // playback layer takes mode and frame rate only when a clip starts.
  void restart(double frame);
  void syncSkins();   // skins_ for the current clip's groups, from skinByGroup_

  std::shared_ptr<const Project> project_;
  ClipInstance instance_;
  Index clip_ = kNoIndex;
  std::string resolution_;
  std::vector<int32_t> skins_;   // per group of the current clip, for the panels
  std::vector<std::pair<std::string, int32_t>> skinByGroup_;   // group name → skin id chosen
  DrawSettings settings_;
  std::vector<PropId> props_;
  LoopMode mode_ = LoopMode::Loop;
  double speed_ = 1, fps_ = 0;
};

}  // namespace hrt::viewer
