// quartet-compare: error metrics of one EXR against a reference EXR (method.md §8).
#include <CLI/CLI.hpp>

#include <cstdio>

#include "io/exr_io.h"
#include "metrics/error_metrics.h"

int main(int argc, char** argv) {
  std::string imagePath, referencePath;
  CLI::App app{"quartet-compare: relMSE, RMSE and MAPE of IMAGE.exr against REFERENCE.exr"};
  app.add_option("image", imagePath)->required();
  app.add_option("reference", referencePath)->required();
  CLI11_PARSE(app, argc, argv);
  try {
    const quartet::Image image = quartet::readExr(imagePath);
    const quartet::Image reference = quartet::readExr(referencePath);
    if (image.width != reference.width || image.height != reference.height) {
      std::fprintf(stderr, "quartet-compare: %s is %dx%d but %s is %dx%d\n", imagePath.c_str(), image.width,
                   image.height, referencePath.c_str(), reference.width, reference.height);
      return 2;
    }
    const quartet::ErrorMetrics m = quartet::computeErrorMetrics(image.rgb, reference.rgb);
    std::printf("relMSE %.6g  RMSE %.6g  MAPE %.6g  mean %.6g  reference mean %.6g  (%zu pixels)  relMSE(eps 1e-3) %.6g\n",
                m.relMse, m.rmse, m.mape, m.meanImage, m.meanReference, m.pixels, m.relMseFine);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "quartet-compare: %s\n", e.what());
    return 2;
  }
  return 0;
}
