// The viewer's Dear ImGui windows: export (clips, props, resolution, skins, sound), playback
// (play, pause, step, timeline, speed, frame rate, loop mode) and view (zoom, background,
// overlays). The inspector is inspector.hpp.
#pragma once

#include "viewer_state.hpp"

namespace hrt::viewer {

void drawExportPanel(ViewerState& state);
void drawPlaybackPanel(ViewerState& state);
void drawViewPanel(ViewerState& state);

}  // namespace hrt::viewer
