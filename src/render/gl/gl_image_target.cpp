// An offscreen RGBA8 framebuffer: screenshots at any size, independent of the window and of the
// default framebuffer's format (which under Xvfb may have no alpha).
#include <epoxy/gl.h>

#include <algorithm>
#include <string>

#include "hrt/gl_renderer.hpp"

namespace hrt {

GlImageTarget::~GlImageTarget() { release(); }

void GlImageTarget::release() {
  if (framebuffer_ != 0) glDeleteFramebuffers(1, &framebuffer_);
  if (colour_ != 0) glDeleteRenderbuffers(1, &colour_);
  framebuffer_ = colour_ = 0;
  width_ = height_ = 0;
}

Status GlImageTarget::resize(int32_t width, int32_t height) {
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
  if (width <= 0 || height <= 0 || width > maxSize || height > maxSize) {
    return makeError(ErrorCode::InvalidArgument, "gl", 0, "image size " + std::to_string(width) + "x" + std::to_string(height) +
                                  " is outside 1…" + std::to_string(maxSize));
  }
  release();
  glGenRenderbuffers(1, &colour_);
  glBindRenderbuffer(GL_RENDERBUFFER, colour_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glGenFramebuffers(1, &framebuffer_);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    release();
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return makeError(ErrorCode::Internal, "gl", 0, "offscreen framebuffer incomplete (status " + std::to_string(status) + ")");
  }
  width_ = width;
  height_ = height;
  glViewport(0, 0, width, height);
  return {};
}

void GlImageTarget::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glViewport(0, 0, width_, height_);
}

void GlImageTarget::clear(const uint8_t rgba[4]) const {
  bind();
  glDisable(GL_SCISSOR_TEST);
  glClearColor(rgba[0] / 255.0f, rgba[1] / 255.0f, rgba[2] / 255.0f, rgba[3] / 255.0f);
  glClear(GL_COLOR_BUFFER_BIT);
}

void GlImageTarget::read(RasterImage& out) const {
  out.width = width_;
  out.height = height_;
  const size_t row = static_cast<size_t>(width_) * 4;
  out.rgba.resize(row * static_cast<size_t>(height_));
  if (out.rgba.empty()) return;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, out.rgba.data());
  // GL's rows go bottom to top.
  for (int32_t y = 0; y < height_ / 2; ++y) {
    std::swap_ranges(out.rgba.begin() + static_cast<ptrdiff_t>(y * row),
                     out.rgba.begin() + static_cast<ptrdiff_t>((y + 1) * row),
                     out.rgba.begin() + static_cast<ptrdiff_t>((height_ - 1 - y) * row));
  }
}

}  // namespace hrt
