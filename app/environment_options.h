#pragma once
// The environment light's command-line options, declared once for every executable
// that loads a scene (quartet, quartet-render, quartet-reference, quartet-bench).
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "scene/environment.h"

namespace quartet {

struct EnvironmentOptions {
  std::string file;
  std::vector<float> color;  // three numbers, or empty
  float strength = 1.f;
  float rotationDegrees = 0.f;

  EnvironmentSettings settings() const {
    EnvironmentSettings s;
    s.file = file;
    if (color.size() == 3) s.color = vec3(color[0], color[1], color[2]);
    s.strength = strength;
    s.rotationDegrees = rotationDegrees;
    return s;
  }
};

inline void addEnvironmentOptions(CLI::App& app, EnvironmentOptions& o) {
  app.add_option("--environment", o.file,
                 "environment light: an equirectangular map (.exr or .hdr, Blender's world "
                 "mapping) lighting the scene from infinitely far away");
  app.add_option("--environment-color", o.color,
                 "environment light of one constant radiance R G B (when no map is given)")
      ->expected(3);
  app.add_option("--environment-strength", o.strength,
                 "multiplies the environment's radiance (Blender's world strength)")
      ->capture_default_str();
  app.add_option("--environment-rotation", o.rotationDegrees,
                 "turns the environment about the up axis (+Y), degrees")
      ->capture_default_str();
}

}  // namespace quartet
