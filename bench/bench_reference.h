#pragma once
// A scene's reference for quartet-bench: DIR/NAME.exr and, optionally, a hard-pixel mask beside
// it (DIR/NAME.mask.png or DIR/NAME.mask.exr; a pixel with any nonzero channel is hard).
#include <filesystem>
#include <string>
#include <vector>

#include "io/image.h"

namespace quartet {

struct BenchReference {
  std::filesystem::path path;
  Image image;
  std::vector<unsigned char> mask;  // one byte per pixel, empty when the scene has no mask
  std::filesystem::path maskPath;
  // The indirect part of the reference, for the photon-only error: NAME.exr minus
  // DIR/NAME.direct.exr (emission and single-scattering direct light, e.g. the path tracer at
  // --max-depth 1), the part photons carry when direct light comes from next-event estimation.
  // Empty without that file.
  std::vector<float> indirect;
  std::filesystem::path directPath;
};

// Throws std::runtime_error with one line naming the file when the reference is missing,
// unreadable, or not width x height, or when a mask or direct-light image exists but is
// unreadable or of another size.
BenchReference loadBenchReference(const std::filesystem::path& directory, const std::string& name,
                                  int width, int height);

}  // namespace quartet
