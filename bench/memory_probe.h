#pragma once
// Peak resident memory of a short render at a given resolution. ru_maxrss is a peak over the
// whole life of a process, so every (method, resolution) is measured in a process of its own:
// quartet-render, which records its peak RSS in PREFIX.json ("memory": {"peakRssBytes"}), is
// run as a child and its JSON read back. The child is the CLI users run, so the figure is what
// a render of that size costs them, not what a benchmark harness happens to hold.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "session/setting_table.h"

namespace quartet {

struct MemoryRunSettings {
  std::filesystem::path renderExecutable;  // the quartet-render to run (siblingExecutable)
  std::filesystem::path scene;
  // The run's settings; kMemoryRunSettings of them are passed, by their declared flags.
  SessionSettings settings = [] {
    SessionSettings s;
    s.method = "sppm";
    return s;
  }();
  int iterations = 1;               // photon iterations, or samples per pixel of the path tracer
  std::filesystem::path outPrefix;  // the child writes PREFIX.exr/.png/.json/.log there
};

// The settings a memory run passes to quartet-render (the photon-only ones for photon methods),
// each as its setting_table.h flag and value: the child renders what the bench's runs render.
inline constexpr std::string_view kMemoryRunSettings[] = {
    "method", "width", "height", "threads", "maxDepth", "photonsPerIteration", "seedCandidates"};

// quartet-render's argv (argv[0] included) for the run.
std::vector<std::string> memoryRunArguments(const MemoryRunSettings& s);

// The peak RSS a quartet-render JSON sidecar records. Throws std::runtime_error with one line
// starting with `source` when the text is not JSON or holds no non-negative integer
// memory.peakRssBytes.
uint64_t peakRssFromRenderJson(const std::string& text, const std::string& source);

// What the sidecar says of the scene's size and load (quartet-render's "geometry" and
// timings.loadPhases); zeros from a sidecar without them.
struct SceneLoadFacts {
  uint64_t storedTriangles = 0, drawnTriangles = 0, instances = 0;
  double loadSeconds = 0.0;  // the load's phases, the BVH's included
};
SceneLoadFacts sceneLoadFromRenderJson(const std::string& text);

struct MemoryMeasurement {
  uint64_t peakRssBytes = 0;
  double wallSeconds = 0.0;  // the child's whole run: start-up, scene, BVH, render, outputs
  SceneLoadFacts scene;
};

// Runs the child (its stdout discarded, its stderr kept in PREFIX.log) and reads PREFIX.json.
// Throws std::runtime_error with one line (the child's last stderr line when it failed).
MemoryMeasurement measurePeakRss(const MemoryRunSettings& s);

// `name` in the directory of the running executable (/proc/self/exe). Throws
// std::runtime_error naming the path when it is not there or not executable.
std::filesystem::path siblingExecutable(const std::string& name);

}  // namespace quartet
