#include "io/output_set.h"

#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "io/exr_io.h"
#include "io/json_io.h"
#include "io/png_io.h"

namespace quartet {
namespace {

std::filesystem::path withSuffix(const std::filesystem::path& prefix, const char* suffix) {
  std::filesystem::path path = prefix;
  path += suffix;
  return path;
}

std::span<const std::byte> asBytes(const std::string& text) {
  return std::as_bytes(std::span(text.data(), text.size()));
}

void createParentDirectory(const std::filesystem::path& path) {
  if (!path.has_parent_path()) return;
  std::error_code error;
  std::filesystem::create_directories(path.parent_path(), error);
  if (error) {
    throw std::runtime_error(path.parent_path().string() +
                             ": cannot create directory: " + error.message());
  }
}

}  // namespace

OutputSet writeOutputs(const std::filesystem::path& prefix, const Image& image,
                       const nlohmann::json& sidecar, float exposureStops, Overwrite mode,
                       ToneCurve curve) {
  if (prefix.empty() || !prefix.has_filename()) {
    throw std::runtime_error(prefix.string() + ": output prefix needs a file name part");
  }
  if (image.width <= 0 || image.height <= 0 || image.rgb.size() != 3 * image.pixelCount()) {
    throw std::runtime_error(prefix.string() + ": cannot write a " + std::to_string(image.width) +
                             "x" + std::to_string(image.height) + " image holding " +
                             std::to_string(image.rgb.size()) + " floats");
  }
  OutputSet set{withSuffix(prefix, ".exr"), withSuffix(prefix, ".png"), withSuffix(prefix, ".json"),
                0, 0};
  for (const auto* path : {&set.exr, &set.png, &set.json}) requireWritableDestination(*path, mode);
  createParentDirectory(set.exr);

  const DisplayTransform transform{exposureStops, curve};
  const DisplayImage display = applyDisplayTransform(image, transform);
  set.nanPixels = display.nanPixels;
  set.infinitePixels = display.infinitePixels;

  nlohmann::json annotated = sidecar;
  annotated["display"] = {{"exposure_stops", exposureStops},
                          {"tone_curve", toneCurveName(curve)},
                          {"nan_pixels", display.nanPixels},
                          {"infinite_pixels", display.infinitePixels}};
  const std::string json = formatJson(annotated);

  std::vector<StagedFile> staged;
  staged.reserve(3);
  staged.emplace_back(set.exr, encodeExr(image, ExrPixelType::Float));
  staged.emplace_back(set.png, encodePng(display));
  staged.emplace_back(set.json, asBytes(json));
  // The JSON goes last: its presence then says the images beside it are complete.
  for (StagedFile& file : staged) file.commit(mode);
  return set;
}

}  // namespace quartet
