#include "io/exr_io.h"

#include <tinyexr.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>

namespace quartet {
namespace {

[[noreturn]] void throwExrError(const std::filesystem::path& path, std::string_view problem) {
  throw std::runtime_error(path.string() + ": " + std::string(problem));
}

// tinyexr reports errors through a heap string the caller must release; its messages may hold
// several newline-terminated lines, joined here so the error stays on one line.
std::string takeTinyexrMessage(const char* message, const char* fallback) {
  if (message == nullptr) return fallback;
  std::string text;
  for (const char* c = message; *c != '\0'; ++c) {
    if (*c != '\n') {
      text += *c;
    } else if (c[1] != '\0') {
      text += "; ";
    }
  }
  FreeEXRErrorMessage(message);
  return text.empty() ? fallback : text;
}

void checkImageShape(const Image& image, const std::filesystem::path& path) {
  if (image.width <= 0 || image.height <= 0) {
    throwExrError(path, "cannot write an empty image (" + std::to_string(image.width) + "x" +
                            std::to_string(image.height) + ")");
  }
  if (image.rgb.size() != image.pixelCount() * 3) {
    throwExrError(path, "image has " + std::to_string(image.rgb.size()) + " floats, expected " +
                            std::to_string(image.pixelCount() * 3));
  }
}

std::vector<unsigned char> readWholeFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throwExrError(path, "cannot open: " + std::generic_category().message(errno));
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)),
                                   std::istreambuf_iterator<char>());
  if (in.bad()) throwExrError(path, "cannot read: " + std::generic_category().message(errno));
  return bytes;
}

struct ParsedHeader {
  EXRHeader header;
  ParsedHeader() { InitEXRHeader(&header); }
  ~ParsedHeader() { FreeEXRHeader(&header); }
  ParsedHeader(const ParsedHeader&) = delete;
  ParsedHeader& operator=(const ParsedHeader&) = delete;
};

struct LoadedImage {
  EXRImage image;
  LoadedImage() { InitEXRImage(&image); }
  ~LoadedImage() { FreeEXRImage(&image); }
  LoadedImage(const LoadedImage&) = delete;
  LoadedImage& operator=(const LoadedImage&) = delete;
};

int findChannel(const EXRHeader& header, const char* name) {
  for (int c = 0; c < header.num_channels; ++c) {
    if (std::strcmp(header.channels[c].name, name) == 0) return c;
  }
  return -1;
}

std::string channelList(const EXRHeader& header) {
  std::string names;
  for (int c = 0; c < header.num_channels; ++c) {
    names += (c ? ", " : "") + std::string(header.channels[c].name);
  }
  return names.empty() ? "none" : names;
}

// After loading, HALF channels have been widened to FLOAT (requested_pixel_types); UINT stays.
float sampleAsFloat(const EXRHeader& header, unsigned char* const* planes, int channel,
                    std::size_t index) {
  if (header.pixel_types[channel] == TINYEXR_PIXELTYPE_UINT) {
    return static_cast<float>(reinterpret_cast<const unsigned int*>(planes[channel])[index]);
  }
  return reinterpret_cast<const float*>(planes[channel])[index];
}

void copyPlanes(const EXRHeader& header, unsigned char* const* planes, const int source[3],
                int planeWidth, int x0, int y0, int width, int height, Image& image) {
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      std::size_t index = static_cast<std::size_t>(y) * planeWidth + x;
      std::size_t out = image.offset(x0 + x, y0 + y);
      for (int c = 0; c < 3; ++c)
        image.rgb[out + c] = sampleAsFloat(header, planes, source[c], index);
    }
  }
}

std::vector<std::byte> encodeNamed(const Image& image, ExrPixelType pixelType,
                                   const std::filesystem::path& label) {
  checkImageShape(image, label);
  const std::size_t count = image.pixelCount();
  // OpenEXR lists channels sorted by name, so viewers expect planes in B, G, R order.
  std::vector<float> planes[3];
  for (auto& plane : planes) plane.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    planes[0][i] = image.rgb[3 * i + 2];
    planes[1][i] = image.rgb[3 * i + 1];
    planes[2][i] = image.rgb[3 * i + 0];
  }
  unsigned char* planePointers[3] = {reinterpret_cast<unsigned char*>(planes[0].data()),
                                     reinterpret_cast<unsigned char*>(planes[1].data()),
                                     reinterpret_cast<unsigned char*>(planes[2].data())};

  EXRImage exrImage;
  InitEXRImage(&exrImage);
  exrImage.images = planePointers;
  exrImage.width = image.width;
  exrImage.height = image.height;
  exrImage.num_channels = 3;

  EXRChannelInfo channels[3];
  std::memset(channels, 0, sizeof channels);
  std::strcpy(channels[0].name, "B");
  std::strcpy(channels[1].name, "G");
  std::strcpy(channels[2].name, "R");
  const int storedType =
      pixelType == ExrPixelType::Half ? TINYEXR_PIXELTYPE_HALF : TINYEXR_PIXELTYPE_FLOAT;
  int inputTypes[3] = {TINYEXR_PIXELTYPE_FLOAT, TINYEXR_PIXELTYPE_FLOAT, TINYEXR_PIXELTYPE_FLOAT};
  int outputTypes[3] = {storedType, storedType, storedType};

  // The header points at stack arrays, so it must not go through FreeEXRHeader.
  EXRHeader header;
  InitEXRHeader(&header);
  header.num_channels = 3;
  header.channels = channels;
  header.pixel_types = inputTypes;
  header.requested_pixel_types = outputTypes;
  header.compression_type = TINYEXR_COMPRESSIONTYPE_ZIP;

  unsigned char* memory = nullptr;
  const char* message = nullptr;
  std::size_t size = SaveEXRImageToMemory(&exrImage, &header, &memory, &message);
  if (size == 0 || memory == nullptr) {
    std::free(memory);
    throwExrError(label, takeTinyexrMessage(message, "tinyexr failed to encode"));
  }
  std::unique_ptr<unsigned char, decltype(&std::free)> owned(memory, &std::free);
  const auto* bytes = reinterpret_cast<const std::byte*>(memory);
  return std::vector<std::byte>(bytes, bytes + size);
}

}  // namespace

std::vector<std::byte> encodeExr(const Image& image, ExrPixelType pixelType) {
  return encodeNamed(image, pixelType, "OpenEXR image");
}

void writeExr(const std::filesystem::path& path, const Image& image, Overwrite mode,
              ExrPixelType pixelType) {
  requireWritableDestination(path, mode);
  writeFileAtomically(path, encodeNamed(image, pixelType, path), mode);
}

Image readExr(const std::filesystem::path& path) {
  const std::vector<unsigned char> bytes = readWholeFile(path);

  EXRVersion version;
  if (ParseEXRVersionFromMemory(&version, bytes.data(), bytes.size()) != TINYEXR_SUCCESS) {
    throwExrError(path, "not an OpenEXR file");
  }
  if (version.multipart || version.non_image) {
    throwExrError(path, "multi-part and deep OpenEXR files are not supported");
  }

  ParsedHeader parsed;
  EXRHeader& header = parsed.header;
  const char* message = nullptr;
  if (ParseEXRHeaderFromMemory(&header, &version, bytes.data(), bytes.size(), &message) !=
      TINYEXR_SUCCESS) {
    throwExrError(path, takeTinyexrMessage(message, "invalid OpenEXR header"));
  }

  int source[3] = {findChannel(header, "R"), findChannel(header, "G"), findChannel(header, "B")};
  if (source[0] < 0 || source[1] < 0 || source[2] < 0) {
    int luminance = findChannel(header, "Y");
    if (luminance < 0) {
      throwExrError(path, "no R, G, B or Y channels (has " + channelList(header) + ")");
    }
    source[0] = source[1] = source[2] = luminance;
  }
  for (int c = 0; c < header.num_channels; ++c) {
    if (header.pixel_types[c] == TINYEXR_PIXELTYPE_HALF) {
      header.requested_pixel_types[c] = TINYEXR_PIXELTYPE_FLOAT;
    }
  }

  LoadedImage loaded;
  EXRImage& exrImage = loaded.image;
  if (LoadEXRImageFromMemory(&exrImage, &header, bytes.data(), bytes.size(), &message) !=
      TINYEXR_SUCCESS) {
    throwExrError(path, takeTinyexrMessage(message, "cannot decode pixels"));
  }

  Image image = Image::filled(exrImage.width, exrImage.height);
  if (header.tiled) {
    // Level 0 only: mip levels below full resolution are of no use to a comparison.
    for (int t = 0; t < exrImage.num_tiles; ++t) {
      const EXRTile& tile = exrImage.tiles[t];
      const int x0 = tile.offset_x * header.tile_size_x;
      const int y0 = tile.offset_y * header.tile_size_y;
      if (x0 + tile.width > image.width || y0 + tile.height > image.height) {
        throwExrError(path, "tile outside the data window");
      }
      copyPlanes(header, tile.images, source, header.tile_size_x, x0, y0, tile.width, tile.height,
                 image);
    }
  } else {
    copyPlanes(header, exrImage.images, source, image.width, 0, 0, image.width, image.height,
               image);
  }
  return image;
}

}  // namespace quartet
