// What the viewer shows: one stage clip of a loaded project at a playhead, with props attached to
// its anchors, as draw data. Its own minimal timing (play modes, speed, frame rate, sound cues)
// until hrt::ClipInstance (playback/) is available to the viewer.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "hrt/evaluate.hpp"
#include "hrt/render.hpp"

namespace hrt::viewer {

enum class LoopMode { Once, Loop, PingPong, Reverse };

class Stage {
 public:
  explicit Stage(std::shared_ptr<const Project> project);

  const Project& project() const { return *project_; }
  // A stage clip (props clips are attached, not shown alone). Keeps resolution, skins, mode.
  void setClip(Index clip);
  Index clip() const { return clip_; }
  void setResolution(const std::string& resolution);
  const std::string& resolution() const { return resolution_; }
  // Skin of a skin group of the current clip (clip-relative group index), or kAllSkins.
  void setSkin(Index group, int32_t skinId);
  int32_t skin(Index group) const;
  void setDrawSettings(const DrawSettings& settings);

  // ---- time ---------------------------------------------------------------------------------
  void setPlaying(bool playing) { playing_ = playing; }
  bool playing() const { return playing_; }
  void setMode(LoopMode mode) { mode_ = mode; }
  LoopMode mode() const { return mode_; }
  void setSpeed(double speed) { speed_ = speed < 0 ? 0 : speed; }
  double speed() const { return speed_; }
  void setFrameRate(double fps) { fpsOverride_ = fps; }   // 0: the clip's (24 when it has none)
  double frameRate() const;
  // Advances by `seconds` when playing; the sounds (Project::sounds) whose time was reached are
  // appended to `sounds`.
  void update(double seconds, std::vector<Index>& sounds);
  void seek(double frame);   // clamped to 1 … length
  void step(int frames);     // pauses, moves by whole frames
  double frame() const { return frame_; }
  double length() const;

  // ---- props --------------------------------------------------------------------------------
  // Attaches props clip `propsClip` at anchor `anchor` (index into the current clip's anchors).
  bool attachProp(Index propsClip, Index anchor);
  void detachProps();
  struct Prop {
    Index propsClip, anchor;
    std::unique_ptr<ClipPose> pose;
    std::unique_ptr<DrawDataBuilder> builder;
    Affine anchorMatrix;
    bool anchorFound = false;
  };
  const std::vector<Prop>& props() const { return props_; }

  // ---- drawing ------------------------------------------------------------------------------
  const ClipPose& pose() const { return *pose_; }
  // Evaluates the current frame and builds the stage's and the props' draw data.
  void evaluate();
  const DrawData& drawData() const { return data_; }
  const DrawData& propData(size_t prop) const { return propData_[prop]; }
  // Bounds of every frame of the clip (for framing the view).
  Bounds clipBounds();

 private:
  void rebuildPose();
  void rebuildProp(Prop& prop);

  std::shared_ptr<const Project> project_;
  Index clip_ = kNoIndex;
  std::string resolution_;
  std::vector<int32_t> skins_;
  DrawSettings settings_;
  std::unique_ptr<ClipPose> pose_;
  std::unique_ptr<DrawDataBuilder> builder_;
  DrawData data_;
  std::vector<Prop> props_;
  std::vector<DrawData> propData_;
  bool playing_ = false;
  LoopMode mode_ = LoopMode::Loop;
  double speed_ = 1, fpsOverride_ = 0;
  double frame_ = 1;
  bool backward_ = false;   // ping-pong's current direction
  double propTime_ = 0;     // seconds props have played
};

}  // namespace hrt::viewer
