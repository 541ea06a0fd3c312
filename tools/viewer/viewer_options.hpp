// hrt-viewer's command line (docs/viewer.md).
#pragma once

#include <string>
#include <vector>

namespace hrt::viewer {

struct ViewerOptions {
  std::string input;          // folder, .tbg or .hrt (optional for the interactive viewer)
  std::string clip;
  double frame = 1;
  std::string size;           // WxH
  std::string view;           // x0,y0,x1,y1
  std::string background = "#000000";
  std::string resolution;
  std::vector<std::string> skins;   // GROUP=SKIN
  int step = 20;
  bool gpuSkinning = false;
  std::string screenshot;     // PNG to write
  bool exit = false;          // with --screenshot: render one frame without the UI and exit
  double from = -1;           // with --exit and ≥ 0: first draw every frame from here up to `frame`
  std::string script;         // interactive test mode: commands run one per frame (ui_script.hpp)
  int frames = 0;             // interactive: quit after this many frames (0: run until closed)
};

}  // namespace hrt::viewer
