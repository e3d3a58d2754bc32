#include "gl_display.h"

#include <cmath>
#include <vector>

#include "display_shaders.h"

namespace quartet {
namespace {

std::string compile(GLuint shader, const char* source) {
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok) return {};
  char log[2048] = {};
  glGetShaderInfoLog(shader, sizeof log, nullptr, log);
  return log[0] ? log : "shader compilation failed";
}

void uploadRgb32f(GLuint texture, const Image& image) {
  glBindTexture(GL_TEXTURE_2D, texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB32F, image.width, image.height, 0, GL_RGB, GL_FLOAT,
               image.rgb.data());
}

GLuint makeTexture() {
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  // Nearest: zoomed-in pixels stay pixels, and each texel reaches the shader exactly.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  return t;
}

}  // namespace

GlDisplay::~GlDisplay() {
  if (program_) glDeleteProgram(program_);
  if (vao_) glDeleteVertexArrays(1, &vao_);
  if (image_) glDeleteTextures(1, &image_);
  if (reference_) glDeleteTextures(1, &reference_);
}

std::string GlDisplay::init() {
  const GLuint vs = glCreateShader(GL_VERTEX_SHADER), fs = glCreateShader(GL_FRAGMENT_SHADER);
  std::string problem = compile(vs, kDisplayVertexShader);
  if (problem.empty()) problem = compile(fs, kDisplayFragmentShader);
  if (problem.empty()) {
    program_ = glCreateProgram();
    glAttachShader(program_, vs);
    glAttachShader(program_, fs);
    glLinkProgram(program_);
    GLint ok = 0;
    glGetProgramiv(program_, GL_LINK_STATUS, &ok);
    if (!ok) {
      char log[2048] = {};
      glGetProgramInfoLog(program_, sizeof log, nullptr, log);
      problem = log[0] ? log : "shader link failed";
    }
  }
  glDeleteShader(vs);
  glDeleteShader(fs);
  if (!problem.empty()) return "display shaders: " + problem;
  glGenVertexArrays(1, &vao_);  // core profile draws need a bound VAO, even an empty one
  image_ = makeTexture();
  reference_ = makeTexture();
  return {};
}

void GlDisplay::uploadImage(const Image& image) {
  uploadRgb32f(image_, image);
  width_ = image.width;
  height_ = image.height;
}

void GlDisplay::uploadReference(const Image* reference) {
  hasReference_ = reference != nullptr;
  if (reference) uploadRgb32f(reference_, *reference);
}

void GlDisplay::draw(const DisplaySettings& s, const DisplayQuad& quad) const {
  if (!width_) return;
  glUseProgram(program_);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, image_);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, reference_);
  glActiveTexture(GL_TEXTURE0);
  glUniform1i(glGetUniformLocation(program_, "uImage"), 0);
  glUniform1i(glGetUniformLocation(program_, "uReference"), 1);
  glUniform1i(glGetUniformLocation(program_, "uHasReference"), hasReference_ ? 1 : 0);
  glUniform1f(glGetUniformLocation(program_, "uExposureScale"), std::exp2(s.exposureStops));
  glUniform1i(glGetUniformLocation(program_, "uCurve"), s.curve == ToneCurve::AcesFilmic ? 1 : 0);
  glUniform1i(glGetUniformLocation(program_, "uMode"), static_cast<int>(s.mode));
  glUniform2f(glGetUniformLocation(program_, "uFalseColorStops"), s.falseColorMinStops,
              s.falseColorMaxStops);
  glUniform2f(glGetUniformLocation(program_, "uScale"), quad.halfWidth, quad.halfHeight);
  glUniform2f(glGetUniformLocation(program_, "uOffset"), quad.centerX, quad.centerY);
  glBindVertexArray(vao_);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  glBindVertexArray(0);
  glUseProgram(0);
}

}  // namespace quartet
