// SDL2 video + an OpenGL 3.3 core context (gl_window.hpp).
#include "gl_window.hpp"

namespace hrt::viewer {

Result<std::unique_ptr<GlWindow>> GlWindow::open(const std::string& title, int width, int height, bool visible) {
  if (SDL_InitSubSystem(SDL_INIT_VIDEO) != 0) {
    return makeError(ErrorCode::Internal, "SDL", 0, std::string("cannot start video (is there a display? try xvfb-run -a): ") + SDL_GetError());
  }
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_MAJOR_VERSION, 3);
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_MINOR_VERSION, 3);
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_PROFILE_MASK, SDL_GL_CONTEXT_PROFILE_CORE);
  SDL_GL_SetAttribute(SDL_GL_DOUBLEBUFFER, 1);
  SDL_GL_SetAttribute(SDL_GL_ALPHA_SIZE, 0);   // screenshots use an offscreen RGBA8 target
  const Uint32 flags = SDL_WINDOW_OPENGL | SDL_WINDOW_ALLOW_HIGHDPI | (visible ? SDL_WINDOW_RESIZABLE : SDL_WINDOW_HIDDEN);
  std::unique_ptr<GlWindow> w(new GlWindow);
  w->window_ = SDL_CreateWindow(title.c_str(), SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED, width, height, flags);
  if (w->window_ == nullptr) return makeError(ErrorCode::Internal, "SDL", 0, std::string("cannot open a window: ") + SDL_GetError());
  w->context_ = SDL_GL_CreateContext(w->window_);
  if (w->context_ == nullptr) {
    return makeError(ErrorCode::Internal, "SDL", 0, std::string("cannot create an OpenGL 3.3 core context: ") + SDL_GetError());
  }
  SDL_GL_MakeCurrent(w->window_, w->context_);
  return w;
}

GlWindow::~GlWindow() {
  if (context_ != nullptr) SDL_GL_DeleteContext(context_);
  if (window_ != nullptr) SDL_DestroyWindow(window_);
  SDL_QuitSubSystem(SDL_INIT_VIDEO);
}

}  // namespace hrt::viewer
