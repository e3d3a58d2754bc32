#include "io/png_io.h"

// Debian's libstb.so carries the implementations, so no STB_*_IMPLEMENTATION here.
#include <stb_image.h>
#include <stb_image_write.h>

#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>

namespace quartet {
namespace {

void appendToBuffer(void* context, void* data, int size) {
  auto* buffer = static_cast<std::vector<std::byte>*>(context);
  const auto* bytes = static_cast<const std::byte*>(data);
  buffer->insert(buffer->end(), bytes, bytes + size);
}

std::vector<std::byte> encodeNamed(const DisplayImage& image, const std::string& label) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != 3 * static_cast<std::size_t>(image.width) * image.height) {
    throw std::runtime_error(label + ": cannot encode a " + std::to_string(image.width) + "x" +
                             std::to_string(image.height) + " image from " +
                             std::to_string(image.rgb.size()) + " bytes");
  }
  std::vector<std::byte> buffer;
  if (stbi_write_png_to_func(&appendToBuffer, &buffer, image.width, image.height, 3,
                             image.rgb.data(), 3 * image.width) == 0) {
    throw std::runtime_error(label + ": PNG encoding failed");
  }
  return buffer;
}

}  // namespace

std::vector<std::byte> encodePng(const DisplayImage& image) {
  return encodeNamed(image, "PNG image");
}

DisplayImage writePng(const std::filesystem::path& path, const Image& image,
                      const DisplayTransform& transform, Overwrite mode) {
  requireWritableDestination(path, mode);
  DisplayImage display = applyDisplayTransform(image, transform);
  writeFileAtomically(path, encodeNamed(display, path.string()), mode);
  return display;
}

DisplayImage readPng(const std::filesystem::path& path) {
  int width = 0, height = 0, channelsInFile = 0;
  std::unique_ptr<stbi_uc, decltype(&stbi_image_free)> pixels(
      stbi_load(path.c_str(), &width, &height, &channelsInFile, 3), &stbi_image_free);
  if (!pixels) {
    throw std::runtime_error(path.string() + ": cannot read PNG: " + stbi_failure_reason());
  }
  DisplayImage image{width, height, {}, 0, 0};
  image.rgb.assign(pixels.get(), pixels.get() + 3 * static_cast<std::size_t>(width) * height);
  return image;
}

}  // namespace quartet
