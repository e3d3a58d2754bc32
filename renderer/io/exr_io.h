#pragma once
// OpenEXR files of linear RGB (via tinyexr): references, renders, anything to compare numerically.
#include <cstddef>
#include <filesystem>
#include <vector>

#include "io/atomic_file.h"
#include "io/image.h"

namespace quartet {

// Float keeps references bit-exact; Half halves the size of previews.
enum class ExrPixelType { Float, Half };

// Scanline EXR, ZIP-compressed (lossless), channels stored as B, G, R as OpenEXR's sorted
// channel list expects. Throws std::runtime_error on an image whose size does not match rgb.
std::vector<std::byte> encodeExr(const Image& image, ExrPixelType pixelType = ExrPixelType::Float);

// Throws std::runtime_error with one line "FILE: problem".
void writeExr(const std::filesystem::path& path, const Image& image, Overwrite mode,
              ExrPixelType pixelType = ExrPixelType::Float);

// Reads R, G, B (any order, any pixel type, scanline or tiled; A and other channels ignored) or
// a luminance-only Y channel as grey. Throws std::runtime_error with one line "FILE: problem".
Image readExr(const std::filesystem::path& path);

}  // namespace quartet
