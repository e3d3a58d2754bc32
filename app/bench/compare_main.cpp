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
  bool boxReference = false;
  app.add_flag("--box-reference", boxReference,
               "filter REFERENCE by the same box: the two compared at a coarser scale, where noise "
               "averages out and a bias between them stays (a reference's bias check)");
  CLI11_PARSE(app, argc, argv);
  try {
    // Box-filters img by box x box pixels in place (its size a multiple of box).
    auto boxFilter = [box](quartet::Image& img, const std::string& path) {
      if (img.width % box || img.height % box) {
        std::fprintf(stderr, "quartet-compare: %s is %dx%d, not a multiple of --box %d\n",
                     path.c_str(), img.width, img.height, box);
        return false;
      }
      quartet::Image small{img.width / box, img.height / box, {}};
      small.rgb.assign(size_t(small.width) * small.height * 3, 0.f);
      for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x)
          for (int c = 0; c < 3; ++c)
            small.rgb[(size_t(y / box) * small.width + x / box) * 3 + c] +=
                img.rgb[(size_t(y) * img.width + x) * 3 + c] / float(box * box);
      img = std::move(small);
      return true;
    };
    quartet::Image image = quartet::readExr(imagePath);
    if (box > 1 && !boxFilter(image, imagePath)) return 2;
    quartet::Image reference = quartet::readExr(referencePath);
    if (box > 1 && boxReference && !boxFilter(reference, referencePath)) return 2;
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
