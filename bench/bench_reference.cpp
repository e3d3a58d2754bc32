#include "bench/bench_reference.h"

#include <stdexcept>

#include "io/exr_io.h"
#include "io/png_io.h"

namespace quartet {

namespace {

std::string sizeText(int width, int height) {
  return std::to_string(width) + "x" + std::to_string(height);
}

template <class Pixels>
std::vector<unsigned char> nonzeroPixels(const Pixels& rgb) {
  std::vector<unsigned char> mask(rgb.size() / 3);
  for (std::size_t p = 0; p < mask.size(); ++p)
    mask[p] = (rgb[3 * p] != 0 || rgb[3 * p + 1] != 0 || rgb[3 * p + 2] != 0) ? 1 : 0;
  return mask;
}

}  // namespace

BenchReference loadBenchReference(const std::filesystem::path& directory, const std::string& name,
                                  int width, int height) {
  BenchReference ref;
  ref.path = directory / (name + ".exr");
  std::error_code ec;
  if (!std::filesystem::is_regular_file(ref.path, ec))
    throw std::runtime_error(ref.path.string() + ": no reference image for scene '" + name +
                             "' (render one with quartet-render, or pass --references DIR)");
  ref.image = readExr(ref.path);
  if (ref.image.width != width || ref.image.height != height)
    throw std::runtime_error(ref.path.string() + ": reference is " +
                             sizeText(ref.image.width, ref.image.height) +
                             " but the benchmark renders " + sizeText(width, height) +
                             " (pass --width and --height to match)");

  // The mask as PNG or EXR, whichever exists (PNG first); either is nonzero where hard.
  auto loadMask = [&](const std::filesystem::path& path, auto read) {
    if (!std::filesystem::is_regular_file(path, ec)) return false;
    const auto mask = read(path);
    ref.maskPath = path;
    ref.mask = nonzeroPixels(mask.rgb);
    if (mask.width != width || mask.height != height)
      throw std::runtime_error(path.string() + ": mask is " + sizeText(mask.width, mask.height) +
                               " but the reference is " + sizeText(width, height));
    return true;
  };
  if (!loadMask(directory / (name + ".mask.png"), readPng))
    loadMask(directory / (name + ".mask.exr"), readExr);
  if (const auto direct = directory / (name + ".direct.exr");
      std::filesystem::is_regular_file(direct, ec)) {
    const Image d = readExr(direct);
    if (d.width != width || d.height != height)
      throw std::runtime_error(direct.string() + ": direct-light image is " +
                               sizeText(d.width, d.height) + " but the reference is " +
                               sizeText(width, height));
    ref.directPath = direct;
    ref.indirect.resize(ref.image.rgb.size());
    for (std::size_t i = 0; i < ref.indirect.size(); ++i)
      ref.indirect[i] = ref.image.rgb[i] - d.rgb[i];
  }
  return ref;
}

}  // namespace quartet
