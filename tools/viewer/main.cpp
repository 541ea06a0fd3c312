// hrt-viewer: the interactive previewer (SDL2 + OpenGL 3.3 + Dear ImGui), and its scriptable
// screenshot mode. See docs/viewer.md.
#include <CLI/CLI.hpp>

#include "screenshot.hpp"
#include "viewer_app.hpp"
#include "viewer_options.hpp"

int main(int argc, char** argv) {
  hrt::viewer::ViewerOptions o;
  CLI::App app{"hrt-viewer: preview a Toon Boom Harmony game export"};
  app.add_option("export", o.input, "export folder, .tbg archive or compiled .hrt file");
  app.add_option("--clip", o.clip, "clip to show (default: the first)");
  app.add_option("--frame", o.frame, "frame (1-based, fractional allowed)");
  app.add_option("--size", o.size, "screenshot size WxH (default: 512 on the longer side)");
  app.add_option("--view", o.view, "world rectangle x0,y0,x1,y1 (default: the clip's bounds)");
  app.add_option("--background", o.background, "#rrggbb or transparent")->capture_default_str();
  app.add_option("--resolution", o.resolution, "sheet resolution (default: the first)");
  app.add_option("--skin", o.skins, "GROUP=SKIN, repeatable");
  app.add_option("--step", o.step, "discretisation step of deformed drawings")->capture_default_str();
  app.add_flag("--gpu-skinning", o.gpuSkinning, "skin deformed drawings in the vertex shader");
  app.add_option("--screenshot", o.screenshot, "write a PNG: with --exit the frame alone, else the window");
  app.add_flag("--exit", o.exit, "with --screenshot: render one frame without the UI, then exit");
  app.add_option("--from", o.from,
                 "with --exit: first draw frames FROM, FROM+1, ... before --frame, printing each draw's upload");
  app.add_option("--script", o.script, "test mode: ';'-separated commands, one per frame (docs/viewer.md)");
  app.add_option("--frames", o.frames, "quit after this many frames");
  CLI11_PARSE(app, argc, argv);
  if (!o.screenshot.empty() && o.exit) return hrt::viewer::runScreenshot(o);
  return hrt::viewer::runViewer(o);
}
