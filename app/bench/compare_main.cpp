// quartet-compare: error metrics of one EXR against a reference EXR (method.md §8).
#include <CLI/CLI.hpp>

#include <cstdio>

#include "io/exr_io.h"
#include "metrics/error_metrics.h"

int main(int argc, char** argv) {
  std::string imagePath, referencePath;
  int box = 1;
  CLI::App app{"quartet-compare: relMSE, RMSE and MAPE of IMAGE.exr against REFERENCE.exr"};
  app.add_option("image", imagePath)->required();
  app.add_option("reference", referencePath)->required();
  app.add_option("--box", box,
                 "box-filter IMAGE by N x N pixels first (compare a 256x256 render with a 128x128 "
                 "reference: --box 2)")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    quartet::Image image = quartet::readExr(imagePath);
    if (box > 1) {
      if (image.width % box || image.height % box) {
        std::fprintf(stderr, "quartet-compare: %s is %dx%d, not a multiple of --box %d\n",
                     imagePath.c_str(), image.width, image.height, box);
        return 2;
      }
      quartet::Image small{image.width / box, image.height / box, {}};
      small.rgb.assign(size_t(small.width) * small.height * 3, 0.f);
      for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
          for (int c = 0; c < 3; ++c)
            small.rgb[(size_t(y / box) * small.width + x / box) * 3 + c] +=
                image.rgb[(size_t(y) * image.width + x) * 3 + c] / float(box * box);
      image = std::move(small);
    }
    const quartet::Image reference = quartet::readExr(referencePath);
    if (image.width != reference.width || image.height != reference.height) {
      std::fprintf(stderr, "quartet-compare: %s is %dx%d but %s is %dx%d\n", imagePath.c_str(),
                   image.width, image.height, referencePath.c_str(), reference.width,
                   reference.height);
      return 2;
    }
    const quartet::ErrorMetrics m = quartet::computeErrorMetrics(image.rgb, reference.rgb);
    std::printf(
        "relMSE %.6g  RMSE %.6g  MAPE %.6g  mean %.6g  reference mean %.6g  (%zu pixels)  "
        "relMSE(eps 1e-3) %.6g\n",
        m.relMse, m.rmse, m.mape, m.meanImage, m.meanReference, m.pixels, m.relMseFine);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "quartet-compare: %s\n", e.what());
    return 2;
  }
  return 0;
}
