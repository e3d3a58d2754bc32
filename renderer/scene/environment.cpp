#include "scene/environment.h"

// Debian's libstb.so carries the implementations (io/png_io.cpp), so no STB_*_IMPLEMENTATION.
#include <stb_image.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <memory>

#include "io/exr_io.h"
#include "scene/scene_error.h"

namespace quartet {
namespace {

// The sampling grid: the map's own cells, at least 64 × 32 so a small or constant map is still
// sampled ∝ sin θ (near-uniformly on the sphere), at most 2048 × 1024 so a 16K map does not need
// gigabytes of CDFs; a coarser cell averages the texels under it.
constexpr int kMinSamplingCellsX = 64, kMinSamplingCellsY = 32;
constexpr int kMaxSamplingCellsX = 2048, kMaxSamplingCellsY = 1024;
constexpr int kMaxMapSide = 1 << 15;

std::string lowerExtension(const std::filesystem::path& p) {
  std::string e = p.extension().string();
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

// readExr's message is "FILE: problem"; the scene error names the file itself.
std::string withoutFilePrefix(const std::string& message, const std::string& file) {
  const std::string prefix = file + ": ";
  return message.rfind(prefix, 0) == 0 ? message.substr(prefix.size()) : message;
}

struct Texels {
  int width = 0, height = 0;
  std::vector<vec3> rgb;
};

std::string fileProblem(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return "environment map not found";
  if (std::filesystem::is_directory(path, ec))
    return "environment map is a directory, not an image";
  const std::string ext = lowerExtension(path);
  if (ext != ".exr" && ext != ".hdr" && ext != ".pic")
    return "environment map must be OpenEXR (.exr) or Radiance HDR (.hdr), not '" +
           path.extension().string() + "'";
  return {};
}

Texels readMap(const std::filesystem::path& path) {
  const std::string file = path.string();
  if (std::string problem = fileProblem(path); !problem.empty()) throw SceneError(file, problem);
  const std::string ext = lowerExtension(path);
  Texels t;
  if (ext == ".exr") {
    Image image;
    try {
      image = readExr(path);
    } catch (const std::runtime_error& e) {
      throw SceneError(file, "cannot read environment map: " + withoutFilePrefix(e.what(), file));
    }
    t.width = image.width;
    t.height = image.height;
    t.rgb.resize(image.pixelCount());
    for (size_t i = 0; i < t.rgb.size(); ++i)
      t.rgb[i] = vec3(image.rgb[3 * i], image.rgb[3 * i + 1], image.rgb[3 * i + 2]);
  } else if (ext == ".hdr" || ext == ".pic") {
    int w = 0, h = 0, channels = 0;
    std::unique_ptr<float, decltype(&stbi_image_free)> pixels(
        stbi_loadf(file.c_str(), &w, &h, &channels, 3), &stbi_image_free);
    if (!pixels)
      throw SceneError(file, std::string("cannot read environment map (Radiance HDR): ") +
                                 stbi_failure_reason());
    t.width = w;
    t.height = h;
    t.rgb.resize(static_cast<size_t>(w) * h);
    for (size_t i = 0; i < t.rgb.size(); ++i)
      t.rgb[i] = vec3(pixels.get()[3 * i], pixels.get()[3 * i + 1], pixels.get()[3 * i + 2]);
  }
  if (t.width < 1 || t.height < 1) throw SceneError(file, "environment map is empty");
  if (t.width > kMaxMapSide || t.height > kMaxMapSide)
    throw SceneError(
        file, "environment map larger than " + std::to_string(kMaxMapSide) + " pixels on a side");
  return t;
}

}  // namespace

std::string EnvironmentSettings::describe() const {
  char text[160];
  if (!file.empty()) {
    std::snprintf(text, sizeof text, " (strength %g, rotation %g deg)", strength, rotationDegrees);
    return file.string() + text;
  }
  if (color) {
    std::snprintf(text, sizeof text, "constant (%g, %g, %g) x strength %g", color->r, color->g,
                  color->b, strength);
    return text;
  }
  return "none";
}

std::string environmentFileProblem(const EnvironmentSettings& s) {
  if (s.file.empty()) return {};
  const std::string problem = fileProblem(s.file);
  return problem.empty() ? problem : s.file.string() + ": " + problem;
}

std::string validateEnvironmentSettings(const EnvironmentSettings& s) {
  if (!(s.strength > 0.f) || !std::isfinite(s.strength))
    return "environment strength must be a positive number";
  if (!std::isfinite(s.rotationDegrees)) return "environment rotation must be a finite angle";
  if (s.color) {
    const vec3 c = *s.color;
    if (!isFinite(c) || c.r < 0.f || c.g < 0.f || c.b < 0.f)
      return "environment colour must be three non-negative numbers";
    if (s.file.empty() && !(maxComponent(c) > 0.f)) return "environment colour is black";
  }
  return {};
}

EnvironmentMap::EnvironmentMap(const EnvironmentSettings& settings) : settings_(settings) {
  const std::string file =
      settings.file.empty() ? std::string("environment") : settings.file.string();
  if (std::string problem = validateEnvironmentSettings(settings); !problem.empty())
    throw SceneError(file, problem);
  Texels t;
  if (!settings.file.empty()) {
    t = readMap(settings.file);
  } else if (settings.color) {
    t.width = t.height = 1;
    t.rgb = {*settings.color};
  } else {
    throw SceneError(file, "no environment map or colour given");
  }
  for (size_t i = 0; i < t.rgb.size(); ++i) {
    const vec3 c = t.rgb[i];
    if (!isFinite(c) || c.r < 0.f || c.g < 0.f || c.b < 0.f)
      throw SceneError(file, "environment map has a NaN, infinite or negative texel at (" +
                                 std::to_string(i % t.width) + ", " + std::to_string(i / t.width) +
                                 ")");
  }
  width_ = t.width;
  height_ = t.height;
  texels_ = std::move(t.rgb);
  for (vec3& c : texels_) c *= settings.strength;
  const float phi = glm::radians(settings.rotationDegrees);
  cosRotation_ = std::cos(phi);
  sinRotation_ = std::sin(phi);

  // ∫ L dω and the mean, each row with its exact solid angle (2π/W)(cos θ_top − cos θ_bottom).
  double integral = 0.0;
  dvec3 sum(0.0);
  for (int y = 0; y < height_; ++y) {
    const double rowSolidAngle =
        2.0 * kPi / width_ *
        (std::cos(kPi * y / height_) - std::cos(kPi * (y + 1) / static_cast<double>(height_)));
    for (int x = 0; x < width_; ++x) {
      const vec3 c = texel(x, y);
      integral += rowSolidAngle * luminance(c);
      sum += rowSolidAngle * dvec3(c);
    }
  }
  luminanceIntegral_ = static_cast<float>(integral);
  mean_ = vec3(sum / (4.0 * kPi));
  if (!(integral > 0.0)) throw SceneError(file, "environment map is black everywhere");
  if (!std::isfinite(integral))
    throw SceneError(file, "environment map times its strength overflows (radiance too large)");

  // Cell weights: the mean luminance of the texels a cell's bilinear lookups can reach (its own
  // texels and one more on each side), so every direction with radiance has a positive density,
  // times sin θ at the cell's centre (the equirectangular map's area element).
  const int cellsX = std::clamp(width_, kMinSamplingCellsX, kMaxSamplingCellsX);
  const int cellsY = std::clamp(height_, kMinSamplingCellsY, kMaxSamplingCellsY);
  std::vector<float> weights(static_cast<size_t>(cellsX) * cellsY);
  for (int cy = 0; cy < cellsY; ++cy) {
    const int y0 = static_cast<int>(std::floor(double(cy) * height_ / cellsY)) - 1;
    const int y1 = static_cast<int>(std::ceil(double(cy + 1) * height_ / cellsY));
    const float sinTheta = std::sin(kPi * (cy + 0.5f) / cellsY);
    for (int cx = 0; cx < cellsX; ++cx) {
      const int x0 = static_cast<int>(std::floor(double(cx) * width_ / cellsX)) - 1;
      const int x1 = static_cast<int>(std::ceil(double(cx + 1) * width_ / cellsX));
      double s = 0.0;
      int n = 0;
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x, ++n) s += luminance(texel(x, y));
      weights[static_cast<size_t>(cy) * cellsX + cx] = static_cast<float>(s / n) * sinTheta;
    }
  }
  distribution_ = Distribution2D(weights, cellsX, cellsY);
}

vec3 EnvironmentMap::texel(int x, int y) const {
  x %= width_;
  if (x < 0) x += width_;
  y = std::clamp(y, 0, height_ - 1);
  return texels_[static_cast<size_t>(y) * width_ + x];
}

vec2 EnvironmentMap::mapCoordinates(vec3 d) const {
  const float x = cosRotation_ * d.x + sinRotation_ * d.z;
  const float z = -sinRotation_ * d.x + cosRotation_ * d.z;
  const float u = 0.5f + std::atan2(z, x) * (0.5f * kInvPi);
  const float t = std::acos(std::clamp(d.y, -1.f, 1.f)) * kInvPi;
  return vec2(u, t);
}

vec3 EnvironmentMap::directionAt(vec2 ut) const {
  const float theta = kPi * ut.y, psi = 2.f * kPi * (ut.x - 0.5f);
  const float sinTheta = std::sin(theta);
  const vec3 r(sinTheta * std::cos(psi), std::cos(theta), sinTheta * std::sin(psi));
  return vec3(cosRotation_ * r.x - sinRotation_ * r.z, r.y,
              sinRotation_ * r.x + cosRotation_ * r.z);
}

vec3 EnvironmentMap::radiance(vec3 d) const {
  const vec2 ut = mapCoordinates(d);
  if (!std::isfinite(ut.x) || !std::isfinite(ut.y)) return vec3(0.f);
  const float fx = ut.x * width_ - 0.5f, fy = ut.y * height_ - 0.5f;
  const float x0 = std::floor(fx), y0 = std::floor(fy);
  const float tx = fx - x0, ty = fy - y0;
  const int ix = static_cast<int>(x0), iy = static_cast<int>(y0);
  return glm::mix(glm::mix(texel(ix, iy), texel(ix + 1, iy), tx),
                  glm::mix(texel(ix, iy + 1), texel(ix + 1, iy + 1), tx), ty);
}

vec3 EnvironmentMap::sample(vec2 u, float* pdf) const {
  float pdfUt = 0.f;
  const vec2 ut = distribution_.sample(u, &pdfUt);
  const float sinTheta = std::sin(kPi * ut.y);
  if (!(pdfUt > 0.f) || !(sinTheta > 0.f)) {
    *pdf = 0.f;
    return vec3(0.f, 1.f, 0.f);
  }
  *pdf = pdfUt / (2.f * kPi * kPi * sinTheta);
  return directionAt(ut);
}

float EnvironmentMap::pdf(vec3 d) const {
  const vec2 ut = mapCoordinates(d);
  // sin θ from the horizontal components, not √(1 − y²): near a pole y rounds to ±1 while the
  // direction sample() returned still has sin θ > 0, and the two densities must agree.
  const float sinTheta = std::hypot(d.x, d.z);
  if (!(sinTheta > 0.f) || !std::isfinite(ut.x)) return 0.f;
  return distribution_.pdf(ut) / (2.f * kPi * kPi * sinTheta);
}

}  // namespace quartet
