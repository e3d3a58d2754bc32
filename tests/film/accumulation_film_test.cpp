// The path tracer's film (film/accumulation_film.h): per-pixel sums divided by the samples per
// pixel, zero before any sample, and cleared back to that.
#include <gtest/gtest.h>

#include <vector>

#include "film/accumulation_film.h"

namespace quartet {
namespace {

TEST(AccumulationFilm, MeanIsTheSumOverTheSamplesPerPixel) {
  AccumulationFilm film(2, 1);
  EXPECT_EQ(film.meanRgb(), std::vector<float>(6, 0.f)) << "no sample yet: black, not NaN";
  film.add(0, vec3(1.f, 2.f, 3.f));
  film.add(0, vec3(3.f, 2.f, 1.f));
  film.add(1, vec3(0.5f, 0.f, 8.f));
  film.addSamplesPerPixel(2);
  EXPECT_EQ(film.samplesPerPixel(), 2u);
  EXPECT_EQ(film.meanRgb(), (std::vector<float>{2.f, 2.f, 2.f, 0.25f, 0.f, 4.f}));
  film.clear();
  EXPECT_EQ(film.samplesPerPixel(), 0u);
  film.add(1, vec3(1.f));
  film.addSamplesPerPixel(1);
  EXPECT_EQ(film.meanRgb(), (std::vector<float>{0.f, 0.f, 0.f, 1.f, 1.f, 1.f}));
}

}  // namespace
}  // namespace quartet
