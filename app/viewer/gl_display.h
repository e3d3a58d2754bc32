#pragma once
// Draws a linear float image through shaders/display.{vert,frag}: uploads the texture (only
// when the GUI has a new frame) and the reference, sets the display settings' uniforms.
#include <string>

#include "gl_headers.h"
#include "io/image.h"
#include "session/session_settings.h"

namespace quartet {

// Where the image quad lies, in normalized device coordinates (centre and half-size).
struct DisplayQuad {
  float centerX = 0.f, centerY = 0.f;
  float halfWidth = 1.f, halfHeight = 1.f;
};

class GlDisplay {
 public:
  GlDisplay() = default;
  ~GlDisplay();
  GlDisplay(const GlDisplay&) = delete;
  GlDisplay& operator=(const GlDisplay&) = delete;

  // Needs a current 3.3 core context. Returns "" or the compiler's or linker's message.
  std::string init();
  void uploadImage(const Image& image);
  void uploadReference(const Image* reference);  // null: none
  void draw(const DisplaySettings& settings, const DisplayQuad& quad) const;
  int imageWidth() const { return width_; }
  int imageHeight() const { return height_; }

 private:
  GLuint program_ = 0, vao_ = 0, image_ = 0, reference_ = 0;
  int width_ = 0, height_ = 0;
  bool hasReference_ = false;
};

}  // namespace quartet
