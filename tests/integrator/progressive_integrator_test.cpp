// makeIntegrator and the method table (render_methods.h): every method is found by the name
// --method takes, and the integrator the factory builds renders what the concrete class renders
// with the same settings, reporting the same counts through the interface.
#include <gtest/gtest.h>

#include <stdexcept>

#include "integrator/render_methods.h"
#include "photon_test_util.h"

namespace quartet {
namespace {

using namespace test;

PhotonSettings tinySettings() {
  PhotonSettings s;
  s.width = 16;
  s.height = 12;
  s.photonsPerIteration = 4000;
  s.seedCandidates = 1000;
  s.seed = 7;
  s.threads = 2;
  return s;
}

TEST(RenderMethods, ThePathTracerAndEveryPhotonMethodAreFoundByName) {
  ASSERT_EQ(std::size(kRenderMethods), 1 + std::size(kPhotonMethods));
  const RenderMethod* pt = findRenderMethod("pt");
  ASSERT_TRUE(pt);
  EXPECT_TRUE(pt->pathTracer());
  for (const PhotonMethod& m : kPhotonMethods) {
    const RenderMethod* found = findRenderMethod(m.name);
    ASSERT_TRUE(found) << m.name;
    EXPECT_EQ(found->photon, &m);
    EXPECT_FALSE(found->pathTracer());
  }
  EXPECT_FALSE(findRenderMethod("bogus"));
}

TEST(MakeIntegrator, PathTracerMatchesTheClassItBuilds) {
  const LoadedScene& ls = cornellBox();
  const PhotonSettings s = tinySettings();
  const auto run = makeIntegrator(ls.scene, *ls.bvh, ls.camera, "pt", s);
  PathTracerSettings ps;
  ps.width = s.width;
  ps.height = s.height;
  ps.seed = s.seed;
  ps.threads = s.threads;
  PathTracer direct(ls.scene, *ls.bvh, ls.camera, ps);
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(run->step());
    direct.renderPass();
  }
  EXPECT_EQ(run->radiance(), direct.film().meanRgb());
  const ProgressiveStats st = run->progressiveStats();
  EXPECT_EQ(st.iterations, 3u);
  EXPECT_EQ(st.paths, 3u * s.width * s.height);
  ASSERT_TRUE(st.pathTracer);
  EXPECT_FALSE(st.photon);
  EXPECT_TRUE(run->radii().empty());
  EXPECT_TRUE(run->photonRadiance().empty());
  EXPECT_FALSE(run->hasChain(0));
  EXPECT_EQ(run->sampleCounts(), std::vector<float>(size_t(s.width) * s.height, 3.f));
  EXPECT_EQ(run->applyProposalSettings(s), "");
  EXPECT_EQ(run->statsJson()["samplesPerPixel"], 3u);
}

TEST(MakeIntegrator, PhotonMethodMatchesTheClassItBuilds) {
  const LoadedScene& ls = cornellBox();
  const PhotonSettings s = tinySettings();
  const auto run = makeIntegrator(ls.scene, *ls.bvh, ls.camera, "rapt", s);
  PhotonIntegrator direct(ls.scene, *ls.bvh, ls.camera, "rapt", s);
  for (int i = 0; i < 2; ++i) {
    EXPECT_TRUE(run->step());
    direct.runIteration();
  }
  EXPECT_EQ(run->radiance(), direct.radiance());
  EXPECT_EQ(run->radii(), direct.film().radii());
  const ProgressiveStats st = run->progressiveStats();
  EXPECT_EQ(st.iterations, 2u);
  EXPECT_EQ(st.paths, direct.stats().lightPaths);
  ASSERT_TRUE(st.photon);
  EXPECT_FALSE(st.pathTracer);
  EXPECT_EQ(st.photon->method, "rapt");
  EXPECT_TRUE(run->hasChain(1));
  EXPECT_FALSE(run->hasChain(2)) << "rapt runs L0 and L1 only";
  EXPECT_FALSE(run->hasChain(kChainCount));
  EXPECT_EQ(run->statsJson()["method"], "rapt");
}

TEST(MakeIntegrator, RefusesAnUnknownMethodAndSettingsThatCannotRun) {
  const LoadedScene& ls = cornellBox();
  PhotonSettings s = tinySettings();
  EXPECT_THROW(makeIntegrator(ls.scene, *ls.bvh, ls.camera, "bogus", s), std::runtime_error);
  s.alpha = 1.5;
  EXPECT_THROW(makeIntegrator(ls.scene, *ls.bvh, ls.camera, "sppm", s), std::runtime_error);
  EXPECT_THROW(PhotonIntegrator(ls.scene, *ls.bvh, ls.camera, "pt", tinySettings()),
               std::invalid_argument);
}

}  // namespace
}  // namespace quartet
