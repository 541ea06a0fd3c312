// An SDL2 window with an OpenGL 3.3 core context: shown for the interactive viewer, hidden for
// screenshots (which draw offscreen and only need the context).
#pragma once

#include <SDL.h>

#include <memory>
#include <string>

#include "hrt/error.hpp"

namespace hrt::viewer {

class GlWindow {
 public:
  static Result<std::unique_ptr<GlWindow>> open(const std::string& title, int width, int height, bool visible);
  ~GlWindow();
  GlWindow(const GlWindow&) = delete;
  GlWindow& operator=(const GlWindow&) = delete;

  SDL_Window* window() const { return window_; }
  SDL_GLContext context() const { return context_; }
  void drawableSize(int& width, int& height) const { SDL_GL_GetDrawableSize(window_, &width, &height); }
  void swap() const { SDL_GL_SwapWindow(window_); }

 private:
  GlWindow() = default;
  SDL_Window* window_ = nullptr;
  SDL_GLContext context_ = nullptr;
};

}  // namespace hrt::viewer
