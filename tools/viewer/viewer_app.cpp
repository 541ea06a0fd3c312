// The interactive viewer's loop (viewer_app.hpp): SDL events, loading and reloading, playback and
// sounds, drawing the stage with the GL backend, then the ImGui windows and overlays on top.
#include "viewer_app.hpp"

#include <epoxy/gl.h>

#include <SDL.h>
#include <imgui.h>
#include <backends/imgui_impl_opengl3.h>
#include <backends/imgui_impl_sdl.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "export_watcher.hpp"
#include "gl_window.hpp"
#include "hrt/gl_renderer.hpp"
#include "hrt/load.hpp"
#include "inspector.hpp"
#include "png_output.hpp"
#include "render_framing.hpp"
#include "sheet_textures.hpp"
#include "ui_script.hpp"
#include "viewer_panels.hpp"
#include "viewer_state.hpp"

namespace hrt::viewer {

namespace {

// The loop's resources besides the state: window, renderer, watcher.
struct Viewer {
  ViewerState st;
  std::unique_ptr<GlWindow> window;
  std::unique_ptr<GlRenderer> renderer;
  ExportWatcher watcher;
  std::vector<Stage::SoundCue> sounds;   // reused: sound events of one update
  int drawableWidth = 1, drawableHeight = 1;
  double pixelsPerPoint = 1;   // drawable pixels per ImGui (window) coordinate
  int reloads = 0;
  uint64_t reloadDeadline = 0;   // script's wait-reload: until a reload or this tick count
};

void uploadTextures(Viewer& v) {
  if (!v.st.stage || v.st.stage->clip() == kNoIndex) return;
  Status s = uploadClipTextures(v.st.stage->pose(), *v.renderer);
  for (const ClipPose* p : v.st.stage->propPoses()) {
    if (s) s = uploadClipTextures(*p, *v.renderer);
  }
  if (!s) v.st.error = "textures: " + s.error().toString();
}

void fit(Viewer& v) {
  if (!v.st.stage) return;
  Bounds b = v.st.stage->clipBounds();
  if (b.empty()) b = Bounds{-100, -100, 100, 100};
  // The free area between the panels (left and right columns, playback bar) on a wide window.
  const double k = v.pixelsPerPoint;
  const bool wide = v.drawableWidth >= 1000 * k && v.drawableHeight >= 600 * k;
  const double left = wide ? 350 * k : 0, right = wide ? 350 * k : 0, bottom = wide ? 140 * k : 0;
  const double areaW = std::max(v.drawableWidth - left - right, 1.0), areaH = std::max(v.drawableHeight - bottom, 1.0);
  const double w = std::max(b.x1 - b.x0, 1.0), h = std::max(b.y1 - b.y0, 1.0);
  v.st.zoom = 0.9 * std::min(areaW / w, areaH / h);
  // Centre the clip in that area: shift the window's centre by the area's offset from it.
  v.st.centreX = (b.x0 + b.x1) / 2 - (left - right) / 2 / v.st.zoom;
  v.st.centreY = (b.y0 + b.y1) / 2 - bottom / 2 / v.st.zoom;
}

// Loads `path`. On failure the error is shown and, for a reload, the last good export stays.
void load(Viewer& v, const std::string& path, bool keepPlace) {
  ViewerState& st = v.st;
  st.path = path;
  std::snprintf(st.pathInput, sizeof st.pathInput, "%s", path.c_str());
  v.watcher.watch(path);
  Result<LoadedProject> loaded = loadProject(path);
  if (!loaded) {
    st.error = loaded.error().toString();
    std::fprintf(stderr, "hrt-viewer: %s\n", st.error.c_str());
    return;
  }
  std::string clipName, resolution;
  double frame = 1;
  bool playing = false;
  if (keepPlace && st.stage && st.stage->clip() != kNoIndex) {
    clipName = std::string(st.project->clipName(st.stage->clip()));
    resolution = st.stage->resolution();
    frame = st.stage->frame();
    playing = st.stage->playing();
  }
  st.error.clear();
  st.stage.reset();   // before the project it points into
  v.renderer->clearTextures();
  st.sound.forget();
  st.project = loaded->project;
  st.warnings = std::move(loaded->diagnostics);
  st.stage = std::make_unique<Stage>(st.project);
  st.selectedNode = kNoIndex;
  DrawSettings settings;
  settings.gpuSkinning = st.gpuSkinning;
  settings.step = st.meshStep;
  st.stage->setDrawSettings(settings);
  if (!clipName.empty()) {
    const Index c = st.project->findClip(clipName);
    if (c != kNoIndex && st.project->clips[c].kind == ClipKind::Stage) st.stage->setClip(c);
    st.stage->setResolution(resolution);
    st.stage->seek(frame);
    st.stage->setPlaying(playing);
  }
  uploadTextures(v);
  if (!keepPlace) st.requestFit = true;
  std::printf("hrt-viewer: opened %s (%zu clips, %zu warnings)\n", path.c_str(), st.project->clips.size(),
              st.warnings.size());
}

Affine worldToPixel(const Viewer& v) {
  const ViewerState& st = v.st;
  return Affine{st.zoom, 0, 0, -st.zoom, v.drawableWidth / 2.0 - st.centreX * st.zoom,
                v.drawableHeight / 2.0 + st.centreY * st.zoom};
}

// Zooms by `factor` keeping the world point under pixel (px, py) where it is.
void zoomAt(Viewer& v, double factor, double px, double py) {
  ViewerState& st = v.st;
  const double wx = st.centreX + (px - v.drawableWidth / 2.0) / st.zoom;
  const double wy = st.centreY - (py - v.drawableHeight / 2.0) / st.zoom;
  st.zoom = std::clamp(st.zoom * factor, 0.01, 100.0);
  st.centreX = wx - (px - v.drawableWidth / 2.0) / st.zoom;
  st.centreY = wy + (py - v.drawableHeight / 2.0) / st.zoom;
}

void stepClip(Viewer& v, int delta) {
  if (!v.st.stage || v.st.stage->clip() == kNoIndex) return;
  const Project& p = *v.st.project;
  const auto n = static_cast<int>(p.clips.size());
  for (int k = 1; k <= n; ++k) {
    const auto c = static_cast<Index>(((static_cast<int>(v.st.stage->clip()) + delta * k) % n + n) % n);
    if (p.clips[c].kind == ClipKind::Stage) {
      v.st.stage->setClip(c, v.st.crossfadeSeconds);
      v.st.selectedNode = kNoIndex;
      v.st.requestTextures = true;
      return;
    }
  }
}

void handleKey(Viewer& v, SDL_Keycode key) {
  ViewerState& st = v.st;
  Stage* s = st.stage && st.stage->clip() != kNoIndex ? st.stage.get() : nullptr;
  switch (key) {
    case SDLK_ESCAPE: st.requestQuit = true; break;
    case SDLK_SPACE: if (s) s->setPlaying(!s->playing()); break;
    case SDLK_LEFT: if (s) s->step(-1); break;
    case SDLK_RIGHT: if (s) s->step(1); break;
    case SDLK_HOME: if (s) s->seek(1); break;
    case SDLK_END: if (s) s->seek(s->length()); break;
    case SDLK_PAGEUP: stepClip(v, -1); break;
    case SDLK_PAGEDOWN: stepClip(v, 1); break;
    case SDLK_f: st.requestFit = true; break;
    case SDLK_r: st.requestReload = true; break;
    case SDLK_PLUS: case SDLK_EQUALS: case SDLK_KP_PLUS: zoomAt(v, 1.25, v.drawableWidth / 2.0, v.drawableHeight / 2.0); break;
    case SDLK_MINUS: case SDLK_KP_MINUS: zoomAt(v, 0.8, v.drawableWidth / 2.0, v.drawableHeight / 2.0); break;
    case SDLK_s: st.overlays.skeleton = !st.overlays.skeleton; break;
    case SDLK_b: st.overlays.bones = !st.overlays.bones; break;
    case SDLK_a: st.overlays.anchors = !st.overlays.anchors; break;
    case SDLK_x: st.overlays.bounds = !st.overlays.bounds; break;
    case SDLK_o: st.overlays.drawOrder = !st.overlays.drawOrder; break;
    default: break;
  }
}

// Handles the pending SDL events; returns false when the window was closed.
bool pollEvents(Viewer& v) {
  const ImGuiIO& io = ImGui::GetIO();
  for (SDL_Event e; SDL_PollEvent(&e);) {
    ImGui_ImplSDL2_ProcessEvent(&e);
    switch (e.type) {
      case SDL_QUIT: return false;
      case SDL_DROPFILE:
        load(v, e.drop.file, false);
        SDL_free(e.drop.file);
        break;
      case SDL_KEYDOWN:
        if (!io.WantCaptureKeyboard) handleKey(v, e.key.keysym.sym);
        break;
      case SDL_MOUSEWHEEL:
        if (!io.WantCaptureMouse) {
          int mx, my;
          SDL_GetMouseState(&mx, &my);
          zoomAt(v, std::pow(1.15, e.wheel.y), mx * v.pixelsPerPoint, my * v.pixelsPerPoint);
        }
        break;
      case SDL_MOUSEMOTION:
        // Any button dragging over the stage (not over a window) pans.
        if (!io.WantCaptureMouse && e.motion.state != 0) {
          v.st.centreX -= e.motion.xrel * v.pixelsPerPoint / v.st.zoom;
          v.st.centreY += e.motion.yrel * v.pixelsPerPoint / v.st.zoom;
        }
        break;
      default: break;
    }
  }
  return true;
}

LoopMode modeNamed(const std::string& s) {
  if (s == "once") return LoopMode::Once;
  if (s == "pingpong" || s == "ping-pong") return LoopMode::PingPong;
  if (s == "reverse") return LoopMode::Reverse;
  return LoopMode::Loop;
}

// Writes the window's back buffer (UI included) as an opaque PNG.
void windowScreenshot(const Viewer& v, const std::string& path) {
  RasterImage image;
  image.width = v.drawableWidth;
  image.height = v.drawableHeight;
  image.rgba.resize(static_cast<size_t>(image.width) * image.height * 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, image.width, image.height, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
  const size_t row = static_cast<size_t>(image.width) * 4;
  for (int32_t y = 0; y < image.height / 2; ++y) {
    std::swap_ranges(image.rgba.begin() + static_cast<ptrdiff_t>(y * row), image.rgba.begin() + static_cast<ptrdiff_t>((y + 1) * row),
                     image.rgba.begin() + static_cast<ptrdiff_t>((image.height - 1 - y) * row));
  }
  for (size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;
  Status s = tools::writePng(image, path);
  std::printf("hrt-viewer: %s %s\n", s ? "wrote" : "cannot write", s ? path.c_str() : s.error().toString().c_str());
}

// Runs one script command; returns how many frames to wait before the next one.
int runCommand(Viewer& v, const ScriptCommand& c, bool& wantScreenshot, std::string& screenshotPath) {
  ViewerState& st = v.st;
  Stage* s = st.stage && st.stage->clip() != kNoIndex ? st.stage.get() : nullptr;
  std::printf("hrt-viewer: script: %s %s\n", c.name.c_str(), c.argument.c_str());
  const double number = std::atof(c.argument.c_str());
  if (c.name == "open") load(v, c.argument, false);
  else if (c.name == "reload") load(v, st.path, true);
  else if (c.name == "wait") return std::max(1, static_cast<int>(number));
  else if (c.name == "wait-reload") {
    v.reloadDeadline = SDL_GetTicks64() + static_cast<uint64_t>(std::max(0.0, number) * 1000);
    return 1;
  }
  else if (c.name == "fit") st.requestFit = true;
  else if (c.name == "zoom") st.zoom = number > 0 ? number : st.zoom;
  else if (c.name == "overlays") {
    // on, off, or a comma-separated list of skeleton, bones, anchors, bounds, order
    const std::string& a = c.argument;
    const auto has = [&](const char* name) { return a == "on" || a.find(name) != std::string::npos; };
    st.overlays = OverlayFlags{has("skeleton"), has("bones"), has("anchors"), has("bounds"), has("order")};
  }
  else if (c.name == "gpu") st.gpuSkinning = c.argument == "on", st.requestDrawSettings = true;
  else if (c.name == "background") {
    uint8_t rgba[4];
    if (tools::parseBackground(c.argument, rgba)) {
      for (int k = 0; k < 3; ++k) st.background[k] = rgba[k] / 255.0f;
    }
  } else if (c.name == "screenshot") {
    wantScreenshot = true;
    screenshotPath = c.argument;
  } else if (c.name == "print") {
    std::printf("hrt-viewer: clips:");
    for (Index k = 0; st.project && k < st.project->clips.size(); ++k) {
      const std::string_view name = st.project->str(st.project->clips[k].name);
      std::printf(" %.*s", static_cast<int>(name.size()), name.data());
    }
    std::printf("\n");
  } else if (s == nullptr) {
    std::printf("hrt-viewer: script: nothing loaded for '%s'\n", c.name.c_str());
  } else if (c.name == "clip") {
    const Index clip = st.project->findClip(c.argument);
    const std::string error = clip == kNoIndex ? "no such clip" : s->setClip(clip, st.crossfadeSeconds);
    if (!error.empty()) std::printf("hrt-viewer: script: clip '%s': %s\n", c.argument.c_str(), error.c_str());
    st.requestTextures = true;
  } else if (c.name == "play") s->setPlaying(true);
  else if (c.name == "pause") s->setPlaying(false);
  else if (c.name == "step") s->step(c.argument.empty() ? 1 : static_cast<int>(number));
  else if (c.name == "seek") s->seek(number);
  else if (c.name == "mode") s->setMode(modeNamed(c.argument));
  else if (c.name == "speed") s->setSpeed(number);
  else if (c.name == "fps") s->setFrameRate(number);
  else if (c.name == "crossfade") st.crossfadeSeconds = std::max(0.0, number);
  else if (c.name == "resolution") {
    if (Status r = s->setResolution(c.argument); !r) std::printf("hrt-viewer: script: %s\n", r.error().message.c_str());
    st.requestTextures = true;
  }
  else if (c.name == "prop") {
    const size_t space = c.argument.find(' ');
    const Index props = st.project->findClip(c.argument.substr(0, space));
    const auto anchor = static_cast<Index>(space == std::string::npos ? 0 : std::atoi(c.argument.c_str() + space + 1));
    const std::string error = s->attachProp(props, anchor);
    if (!error.empty()) std::printf("hrt-viewer: script: cannot attach '%s': %s\n", c.argument.c_str(), error.c_str());
    st.requestTextures = true;
  } else if (c.name == "detach") s->detachProps();
  else if (c.name == "select") st.selectedNode = s->pose().findNode(c.argument);
  else std::printf("hrt-viewer: script: unknown command '%s'\n", c.name.c_str());
  return 1;
}

void printState(const Viewer& v, int frames) {
  const ViewerState& st = v.st;
  const bool shown = st.stage && st.stage->clip() != kNoIndex;
  const std::string clip = shown ? std::string(st.project->clipName(st.stage->clip())) : "";
  // The skins shown, as group:skin-id pairs of the current clip ("-" for every skin).
  std::string skins;
  if (shown) {
    const Clip& c = st.project->clips[st.stage->clip()];
    for (Index g = 0; g < c.groups.count; ++g) {
      const int32_t skin = st.stage->skin(g);
      skins += (skins.empty() ? "" : ",") + std::string(st.project->str(st.project->groups[c.groups.first + g].name)) +
               ":" + (skin == kAllSkins ? std::string("-") : std::to_string(skin));
    }
  }
  std::printf("hrt-viewer: state: clip=%s frame=%.3f playing=%d fading=%d props=%zu sounds=%d reloads=%d frames=%d "
              "gpu=%d step=%d skins=%s error=%s\n",
              clip.c_str(), shown ? st.stage->frame() : 0.0, shown && st.stage->playing() ? 1 : 0,
              shown && st.stage->crossfading() ? 1 : 0,
              shown ? st.stage->propCount() : 0, st.sound.played(), v.reloads, frames,
              st.stage && st.stage->drawSettings().gpuSkinning ? 1 : 0, st.stage ? st.stage->drawSettings().step : 0,
              skins.empty() ? "none" : skins.c_str(), st.error.empty() ? "none" : st.error.c_str());
}

}  // namespace

int runViewer(const ViewerOptions& o) {
  Viewer v;
  Result<std::unique_ptr<GlWindow>> window = GlWindow::open("hrt-viewer", 1280, 800, true);
  if (!window) {
    std::fprintf(stderr, "hrt-viewer: error: %s\n", window.error().toString().c_str());
    return 1;
  }
  v.window = std::move(*window);
  SDL_GL_SetSwapInterval(o.script.empty() && o.frames == 0 ? 1 : 0);   // tests run as fast as they can
  Result<std::unique_ptr<GlRenderer>> renderer = GlRenderer::create();
  if (!renderer) {
    std::fprintf(stderr, "hrt-viewer: error: %s\n", renderer.error().toString().c_str());
    return 1;
  }
  v.renderer = std::move(*renderer);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;   // no imgui.ini left in the working folder
  ImGui::StyleColorsDark();
  ImGui_ImplSDL2_InitForOpenGL(v.window->window(), v.window->context());
  ImGui_ImplOpenGL3_Init("#version 330 core");

  // Before the export loads: its draw settings are made from these.
  v.st.gpuSkinning = o.gpuSkinning;
  v.st.meshStep = o.step;
  if (!o.input.empty()) {
    load(v, o.input, false);
    if (v.st.stage && !o.clip.empty()) {
      const Index c = v.st.project->findClip(o.clip);
      if (c != kNoIndex && v.st.project->clips[c].kind == ClipKind::Stage) v.st.stage->setClip(c);
    }
    if (v.st.stage) {
      // Bad options are shown in the window and printed, not dropped.
      auto optionError = [&](const std::string& message) {
        v.st.error = message;
        std::fprintf(stderr, "hrt-viewer: %s\n", message.c_str());
      };
      if (Status s = v.st.stage->setResolution(o.resolution); !s) optionError("--resolution: " + s.error().message);
      for (const std::string& choice : o.skins) {
        const size_t eq = choice.find('=');
        const Status s = eq == std::string::npos ? Status(runtimeError(ErrorCode::InvalidArgument, "expects GROUP=SKIN"))
                                                 : v.st.stage->setSkin(std::string_view(choice).substr(0, eq),
                                                                       std::string_view(choice).substr(eq + 1));
        if (!s) optionError("--skin '" + choice + "': " + s.error().message);
      }
      v.st.stage->seek(o.frame);
      uploadTextures(v);
    }
  } else {
    v.st.error = "no export open: drop a folder, .tbg or .hrt here, or type a path above";
  }
  uint8_t bg[4];
  if (tools::parseBackground(o.background, bg) && o.background != "#000000") {
    for (int k = 0; k < 3; ++k) v.st.background[k] = bg[k] / 255.0f;
  }
  const std::vector<ScriptCommand> script = parseScript(o.script);
  size_t nextCommand = 0;
  int waitFrames = 0;
  const bool scripted = !o.script.empty() || o.frames > 0;
  Uint64 last = SDL_GetPerformanceCounter();
  int frames = 0;
  for (;;) {
    if (!pollEvents(v) || v.st.requestQuit) break;
    int windowWidth, windowHeight;
    SDL_GetWindowSize(v.window->window(), &windowWidth, &windowHeight);
    v.window->drawableSize(v.drawableWidth, v.drawableHeight);
    v.pixelsPerPoint = windowWidth > 0 ? static_cast<double>(v.drawableWidth) / windowWidth : 1;

    // Scripts step time by a fixed 1/60 s so that a test sees the same frames on any machine.
    const Uint64 now = SDL_GetPerformanceCounter();
    double seconds = static_cast<double>(now - last) / static_cast<double>(SDL_GetPerformanceFrequency());
    last = now;
    if (scripted) seconds = 1.0 / 60.0;
    seconds = std::min(seconds, 0.1);

    bool wantScreenshot = false;
    std::string screenshotPath;
    if (waitFrames > 0) --waitFrames;
    if (v.reloadDeadline != 0 && SDL_GetTicks64() < v.reloadDeadline) waitFrames = std::max(waitFrames, 1);
    else v.reloadDeadline = 0;
    while (waitFrames == 0 && nextCommand < script.size()) {
      waitFrames = runCommand(v, script[nextCommand++], wantScreenshot, screenshotPath);
      if (wantScreenshot) break;
    }
    if (v.st.requestOpen) load(v, v.st.pathInput, false);
    if (v.st.requestReload || v.watcher.changed(SDL_GetTicks64())) {
      std::printf("hrt-viewer: reloading %s\n", v.st.path.c_str());
      load(v, v.st.path, true);
      ++v.reloads;
      v.reloadDeadline = 0;
    }
    v.st.requestOpen = v.st.requestReload = false;

    Stage* stage = v.st.stage && v.st.stage->clip() != kNoIndex ? v.st.stage.get() : nullptr;
    if (stage) {
      if (v.st.requestDrawSettings) {
        DrawSettings settings;
        settings.gpuSkinning = v.st.gpuSkinning;
        settings.step = v.st.meshStep;
        stage->setDrawSettings(settings);
        v.st.requestDrawSettings = false;
      }
      v.sounds.clear();
      stage->update(seconds, v.sounds);
      for (const Stage::SoundCue& s : v.sounds) v.st.sound.play(*v.st.project, s.sound, s.offset);
      if (v.st.requestTextures) {   // after the update, which evaluates new clips and props
        uploadTextures(v);
        v.st.requestTextures = false;
      }
    }
    if (v.st.requestFit) {
      fit(v);
      v.st.requestFit = false;
    }

    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplSDL2_NewFrame();
    ImGui::NewFrame();
    drawExportPanel(v.st);
    drawPlaybackPanel(v.st);
    drawViewPanel(v.st);
    if (stage) {
      drawInspector(stage->pose(), v.st.selectedNode);
      const double k = 1.0 / v.pixelsPerPoint;
      Affine toScreen = worldToPixel(v);
      toScreen = Affine{toScreen.a * k, 0, 0, toScreen.d * k, toScreen.tx * k, toScreen.ty * k};
      drawOverlays(stage->pose(), stage->drawData(), v.st.overlays, toScreen, v.st.selectedNode);
    }
    ImGui::Render();

    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, v.drawableWidth, v.drawableHeight);
    glClearColor(v.st.background[0], v.st.background[1], v.st.background[2], 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    if (stage) {
      const Affine m = worldToPixel(v);
      v.renderer->draw(stage->drawData(), m, v.drawableWidth, v.drawableHeight, v.st.gpuSkinning);
    }
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    if (wantScreenshot) windowScreenshot(v, screenshotPath);
    v.window->swap();

    ++frames;
    if (o.frames > 0 && frames >= o.frames) break;
    if (!o.script.empty() && o.frames == 0 && nextCommand >= script.size() && waitFrames <= 1 && v.reloadDeadline == 0) break;
  }
  if (scripted) printState(v, frames);

  v.st.stage.reset();
  v.renderer.reset();
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplSDL2_Shutdown();
  ImGui::DestroyContext();
  return 0;
}

}  // namespace hrt::viewer
