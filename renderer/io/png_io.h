#pragma once
// 8-bit sRGB PNGs (via stb): the tone-mapped companion of every EXR, and a reader for tests.
#include <cstddef>
#include <filesystem>
#include <vector>

#include "io/atomic_file.h"
#include "io/image.h"
#include "io/tonemap.h"

namespace quartet {

std::vector<std::byte> encodePng(const DisplayImage& image);

// Applies the display transform, writes the PNG atomically and returns the transformed image,
// whose nanPixels / infinitePixels say what the transform had to hide. Throws std::runtime_error
// with one line "FILE: problem".
DisplayImage writePng(const std::filesystem::path& path, const Image& image,
                      const DisplayTransform& transform, Overwrite mode);

// Any 8-bit PNG as RGB (grey and alpha converted by stb); counts are zero.
DisplayImage readPng(const std::filesystem::path& path);

}  // namespace quartet
