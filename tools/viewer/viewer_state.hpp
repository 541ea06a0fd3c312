// Everything the interactive viewer knows between frames: the export, what is shown and how.
// The panels (viewer_panels.hpp) read and change it; the loop (viewer_app.cpp) acts on requests.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "hrt/error.hpp"
#include "hrt/project.hpp"
#include "overlays.hpp"
#include "sound_player.hpp"
#include "stage.hpp"

namespace hrt::viewer {

struct ViewerState {
  // ---- the export ----
  std::string path;                          // what is (or was last tried to be) open
  std::shared_ptr<const Project> project;    // null: nothing loaded
  Diagnostics warnings;
  std::string error;                         // the last load (or texture) error, shown in the window
  std::unique_ptr<Stage> stage;
  char pathInput[1024] = {};

  // ---- view ----
  double zoom = 1;                           // drawable pixels per world unit
  double centreX = 0, centreY = 0;           // world point at the middle of the window
  float background[3] = {0.16f, 0.17f, 0.20f};
  OverlayFlags overlays;
  Index selectedNode = kNoIndex;
  bool gpuSkinning = false;
  int32_t meshStep = 20;                     // DrawSettings::step (--step)

  // ---- props ----
  int propsChoice = 0, anchorChoice = 0;
  double crossfadeSeconds = 0;               // > 0: switching clips crossfades

  // ---- sound ----
  SoundPlayer sound;

  // ---- requests from the UI, handled by the loop ----
  bool requestOpen = false, requestReload = false, requestFit = false, requestQuit = false;
  bool requestDrawSettings = false;          // gpuSkinning changed
  bool requestTextures = false;              // clip, resolution or props changed: upload sheets
};

}  // namespace hrt::viewer
