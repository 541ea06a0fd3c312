// Scriptable mode: one frame drawn by the GL backend, framed as `hrt render` frames it, written
// to a PNG.
#pragma once

#include "viewer_options.hpp"

namespace hrt::viewer {

// Returns the process exit status; errors are printed to stderr.
int runScreenshot(const ViewerOptions& options);

}  // namespace hrt::viewer
