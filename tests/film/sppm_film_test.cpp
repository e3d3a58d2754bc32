// The SPPM film (film/sppm_film.h): the running estimate a viewer shows is the update's
// radiance, and an update done in pixel ranges on the workers is the whole update, bit for bit.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "film/sppm_film.h"

namespace quartet {
namespace {

TEST(SppmFilm, TentativeRadianceIsTheUpdatedRadiance) {
  SppmFilm film(3, 1), copy(3, 1);
  const std::vector<float> footprint{0.1f, 0.2f, 0.f};
  film.initializeRadii(footprint, 2.f);
  copy.initializeRadii(footprint, 2.f);
  // update() takes one iteration's float sums, the running estimate their double sum.
  const std::vector<vec3> phi{vec3(1e-3f, 2e-3f, 3e-3f), vec3(0.f), vec3(5e-4f)};
  const std::vector<dvec3> phiD{dvec3(phi[0]), dvec3(phi[1]), dvec3(phi[2])};
  const std::vector<uint32_t> photons{4, 0, 2};
  const std::vector<double> photonsD{4.0, 0.0, 2.0};
  const std::vector<vec3> direct{vec3(0.1f), vec3(0.2f), vec3(0.f)};
  for (int i = 0; i < 2; ++i) {
    const std::vector<float> tentative =
        film.tentativeRadiance(phiD, photonsD, 1000.0, 0.7, direct);
    film.update(phi, photons, 1000.0, 0.7, direct);
    EXPECT_EQ(tentative, film.radiance());
  }
}

// The integrator updates the film in pixel ranges on its workers (beginUpdate, updatePixels per
// range, finishUpdate): the result must be update()'s, bit for bit, in any order of the ranges,
// per-chain τ included.
TEST(SppmFilm, UpdateInRangesIsTheWholeUpdate) {
  constexpr int n = 7;
  SppmFilm whole(n, 1), parts(n, 1);
  std::vector<float> footprint(n);
  std::vector<vec3> phi(n), direct(n);
  std::vector<uint32_t> photons(n);
  std::vector<std::vector<dvec3>> chain(2, std::vector<dvec3>(n));
  for (int j = 0; j < n; ++j) {
    footprint[j] = 0.05f * (j + 1);
    phi[j] = vec3(1e-3f * j, 2e-4f, 3e-3f / (j + 1));
    direct[j] = vec3(0.01f * j);
    photons[j] = static_cast<uint32_t>(j % 3);
    chain[0][j] = dvec3(phi[j]) * 0.25;
    chain[1][j] = dvec3(phi[j]) * 0.75;
  }
  whole.initializeRadii(footprint, 1.5f);
  parts.initializeRadii(footprint, 1.5f);
  for (int iteration = 0; iteration < 3; ++iteration) {
    whole.update(phi, photons, 500.0, 0.7, direct, chain);
    parts.beginUpdate(chain.size());
    parts.updatePixels(4, n, phi, photons, 500.0, 0.7, direct, chain);  // out of order
    parts.updatePixels(0, 4, phi, photons, 500.0, 0.7, direct, chain);
    parts.finishUpdate(500.0);
  }
  EXPECT_EQ(parts.iterations(), whole.iterations());
  EXPECT_EQ(parts.emittedPaths(), whole.emittedPaths());
  EXPECT_EQ(parts.radiance(), whole.radiance());
  for (int c = 0; c < 2; ++c) EXPECT_EQ(parts.chainRadiance(c), whole.chainRadiance(c));
  for (int j = 0; j < n; ++j) EXPECT_EQ(parts.pixels()[j].radius, whole.pixels()[j].radius) << j;
}

}  // namespace
}  // namespace quartet
