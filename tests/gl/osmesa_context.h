#pragma once
// A headless OpenGL 3.3 core context (deps.md pitfall 5) with an RGBA8 framebuffer object of
// the requested size bound for drawing and reading.
#include <GL/osmesa.h>

#include <cstdint>
#include <vector>

#include "gl_headers.h"

namespace quartet::test {

class OsMesaContext {
 public:
  OsMesaContext(int width, int height)
      : width_(width), height_(height), buffer_(size_t(width) * height * 4) {
    const int attribs[] = {OSMESA_FORMAT,
                           OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,
                           24,
                           OSMESA_PROFILE,
                           OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION,
                           3,
                           OSMESA_CONTEXT_MINOR_VERSION,
                           3,
                           0};
    context_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!context_ || !OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width, height))
      return;
    glGenFramebuffers(1, &fbo_);
    glGenRenderbuffers(1, &color_);
    glBindRenderbuffer(GL_RENDERBUFFER, color_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
    ok_ = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    glViewport(0, 0, width, height);
  }
  ~OsMesaContext() {
    if (fbo_) glDeleteFramebuffers(1, &fbo_);
    if (color_) glDeleteRenderbuffers(1, &color_);
    if (context_) OSMesaDestroyContext(context_);
  }
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  bool ok() const { return ok_; }
  // RGBA bytes, row 0 at the top (glReadPixels returns the bottom row first).
  std::vector<uint8_t> readTopDown() const {
    std::vector<uint8_t> bottomUp(size_t(width_) * height_ * 4), out(bottomUp.size());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, bottomUp.data());
    const size_t row = size_t(width_) * 4;
    for (int y = 0; y < height_; ++y)
      std::copy_n(bottomUp.begin() + (height_ - 1 - y) * row, row, out.begin() + y * row);
    return out;
  }

 private:
  int width_, height_;
  std::vector<uint8_t> buffer_;
  OSMesaContext context_ = nullptr;
  GLuint fbo_ = 0, color_ = 0;
  bool ok_ = false;
};

}  // namespace quartet::test
