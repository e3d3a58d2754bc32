#pragma once
// Light from infinitely far away: an equirectangular (latitude–longitude) radiance map, or one
// constant colour, times a strength, turned about the up axis. glTF has no standard
// for it, so it comes from the command line or the viewer, never from the file.
//
// Mapping (Blender's, so a world made there renders the same; assets/blender/README.md says how it
// was measured): a direction d = (X, Y, Z) in glTF axes (+Y up) is first turned by the rotation φ,
// d' = R_y(φ) d, then looked up at column u = 0.5 + atan2(Z', X')/(2π) and row t = acos(Y')/π
// (t = 0 the file's top row, straight up). Bilinear lookups, repeat in u, clamped in t.
//
// Sampling: a piecewise-constant density over the map's cells ∝ luminance · sin θ
// (sampling/distribution2d.h), p(ω) = p(u, t) / (2π² sin θ) (Pharr et al. §12.6).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "math/vec.h"
#include "sampling/distribution2d.h"

namespace quartet {

struct EnvironmentSettings {
  std::filesystem::path file;   // .exr or .hdr; empty: the constant colour (if any)
  std::optional<vec3> color;    // constant radiance, used when no file is given
  float strength = 1.f;         // multiplies the map (Blender's world strength)
  float rotationDegrees = 0.f;  // about +Y, d' = R_y(φ) d as above

  bool enabled() const { return !file.empty() || color.has_value(); }
  bool operator==(const EnvironmentSettings&) const = default;
  // One line, e.g. "sky.exr (strength 1.5, rotation 30°)" or "constant (0.5, 0.5, 0.5)".
  std::string describe() const;
};

// An empty string, or one line saying what is wrong (negative or non-finite strength, rotation or
// colour), for the settings' validation before anything is loaded.
std::string validateEnvironmentSettings(const EnvironmentSettings& s);

// "FILE: problem" when the map file is missing, a directory or not .exr/.hdr; empty otherwise (or
// without a file). A check before a window opens; reading the file may still fail later.
std::string environmentFileProblem(const EnvironmentSettings& s);

class EnvironmentMap {
 public:
  // Reads the file (or makes the constant map). Throws SceneError naming the file: missing,
  // unreadable, not EXR or Radiance HDR, empty, NaN/inf or negative texels, black everywhere.
  explicit EnvironmentMap(const EnvironmentSettings& settings);

  const EnvironmentSettings& settings() const { return settings_; }
  int width() const { return width_; }
  int height() const { return height_; }

  // Radiance arriving from direction d (unit, pointing away from the scene towards the sky).
  vec3 radiance(vec3 d) const;
  // A direction with solid-angle density *pdf (0 when nothing could be sampled).
  vec3 sample(vec2 u, float* pdf) const;
  float pdf(vec3 d) const;
  // ∫ L dω over the sphere, luminance (for the choice of emitter by power).
  float luminanceIntegral() const { return luminanceIntegral_; }
  vec3 meanRadiance() const { return mean_; }

 private:
  vec2 mapCoordinates(vec3 d) const;  // (u, t) of world direction d
  vec3 directionAt(vec2 ut) const;    // the inverse
  vec3 texel(int x, int y) const;

  EnvironmentSettings settings_;
  int width_ = 0, height_ = 0;
  std::vector<vec3> texels_;  // row-major, row 0 at the top (t = 0), strength applied
  float cosRotation_ = 1.f, sinRotation_ = 0.f;
  Distribution2D distribution_;  // over the sampling grid (≤ kMaxSamplingCells per axis)
  float luminanceIntegral_ = 0.f;
  vec3 mean_{0.f};
};

}  // namespace quartet
