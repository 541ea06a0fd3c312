// The viewer's test mode (--script): commands separated by ';', run one per UI frame, so that a
// test can drive the real UI loop — open, play, pause, switch clip … — and check the state printed
// at exit. Commands (docs/viewer.md): open PATH, reload, clip NAME, play, pause, step N, seek F,
// mode once|loop|pingpong|reverse, speed S, fps F, crossfade SECONDS, resolution NAME,
// prop PROPSCLIP ANCHOR_INDEX, detach, overlays on|off|LIST (skeleton,bones,anchors,bounds,order),
// select NODE, zoom Z, fit, background #rrggbb, gpu on|off, wait N (frames), wait-reload SECONDS
// (until the export changed on disk and was reloaded, or that long), screenshot PATH (the whole
// window, UI included), print (the clip names).
#pragma once

#include <string>
#include <vector>

namespace hrt::viewer {

struct ScriptCommand {
  std::string name, argument;
};

std::vector<ScriptCommand> parseScript(const std::string& script);

}  // namespace hrt::viewer
