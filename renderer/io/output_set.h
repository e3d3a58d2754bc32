#pragma once
// The files of one finished (or snapshotted) render: PREFIX.exr (linear float), PREFIX.png
// (display-transformed) and PREFIX.json (settings and statistics), written all or nothing as far
// as a refused overwrite or a failed encode is concerned.
#include <filesystem>

#include <nlohmann/json.hpp>

#include "io/atomic_file.h"
#include "io/image.h"
#include "io/tonemap.h"

namespace quartet {

struct OutputSet {
  std::filesystem::path exr;
  std::filesystem::path png;
  std::filesystem::path json;
  std::size_t nanPixels = 0;  // as counted by the PNG's display transform
  std::size_t infinitePixels = 0;
};

// PREFIX + ".exr" etc. (appended, so a prefix "render.v2" keeps its dot). Creates the parent
// directory if missing. With Overwrite::No, checks all three destinations first and writes
// nothing if any exists. All three files are encoded and staged beside their destinations before
// the first one is moved into place, so a full disk or encoding error also leaves nothing new.
// The sidecar is `sidecar` plus a "display" object recording the PNG's exposure, tone curve and
// non-finite pixel counts. Throws std::runtime_error with one line "FILE: problem".
OutputSet writeOutputs(const std::filesystem::path& prefix, const Image& image,
                       const nlohmann::json& sidecar, float exposureStops, Overwrite mode,
                       ToneCurve curve = ToneCurve::Clamp);

}  // namespace quartet
