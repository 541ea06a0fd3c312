// The interactive viewer: window, UI, playback and reload loop.
#pragma once

#include "viewer_options.hpp"

namespace hrt::viewer {

// Returns the process exit status.
int runViewer(const ViewerOptions& options);

}  // namespace hrt::viewer
