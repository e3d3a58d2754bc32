#pragma once
// The hard scenes of assets/hard, loaded once per test executable, and the checks every
// render of them must pass whatever the method: finite non-negative film, consistent statistics.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "integrator/path_tracer.h"
#include "integrator/photon_integrator.h"
#include "scene/camera_select.h"
#include "scene/gltf_loader.h"

namespace quartet::test {

inline constexpr const char* kHardScenes[] = {
    "door-nearly-closed",
    "keyhole",
    "sealed-light",
    "thin-walled-box",
    "glass-mirror-room",
    "tiny-bright-light",
    "sds",
    "light-in-glass-sphere",
    "camera-inside-object",
    "degenerate-geometry",
    "scale-1e-3",
    "scale-1e5",
    "ior-one",
    "furnace-spheres",
    "tir-trap",
};

struct HardScene {
  Scene scene;
  std::unique_ptr<EmbreeBvh> bvh;
  Camera camera;
  explicit HardScene(const std::string& name)
      : scene(loadGltfScene(std::string(QUARTET_ASSETS_DIR) + "/hard/" + name + ".gltf")),
        bvh(std::make_unique<EmbreeBvh>(scene)),
        camera(selectCamera(scene, "", nullptr)) {}
};

// Scenes are shared by the tests of one executable (loading and building the BVH once each).
inline const HardScene& hardScene(const std::string& name) {
  static std::map<std::string, std::unique_ptr<HardScene>> loaded;
  auto& slot = loaded[name];
  if (!slot) slot = std::make_unique<HardScene>(name);
  return *slot;
}

// Every value finite and >= 0; reports the first offender.
inline ::testing::AssertionResult finiteNonNegative(std::span<const float> v) {
  for (size_t i = 0; i < v.size(); ++i)
    if (!(std::isfinite(v[i]) && v[i] >= 0.f))
      return ::testing::AssertionFailure() << "value " << i << " of " << v.size() << " is " << v[i];
  return ::testing::AssertionSuccess();
}

inline bool allZero(std::span<const float> v) {
  for (float x : v)
    if (x != 0.f) return false;
  return true;
}

inline bool finiteNonNegative(double x) {
  return std::isfinite(x) && x >= 0.0;
}

// The film and statistics of a photon integrator after any iteration: no NaN or inf anywhere in the
// film, every b_c finite and >= 0, chain MIS weights in [0, 1], acceptance rates in [0, 1] with
// accepts <= attempts, swaps likewise.
inline void expectStablePhotonState(const PhotonIntegrator& integrator, const std::string& where) {
  SCOPED_TRACE(where);
  EXPECT_TRUE(finiteNonNegative(integrator.radiance()));
  for (int c = 0; c < kChainCount; ++c)
    EXPECT_TRUE(finiteNonNegative(integrator.chainRadiance(c))) << "chain " << c;
  for (const SppmPixel& p : integrator.film().pixels()) {
    ASSERT_TRUE(std::isfinite(p.radius) && p.radius > 0.f) << p.radius;
    ASSERT_TRUE(finiteNonNegative(p.n)) << p.n;
    for (int k = 0; k < 3; ++k) {
      ASSERT_TRUE(finiteNonNegative(p.tau[k])) << p.tau[k];
      ASSERT_TRUE(finiteNonNegative(p.directSum[k])) << p.directSum[k];
    }
  }

  const PhotonStats& st = integrator.stats();
  const PhotonSettings& s = integrator.settings();
  EXPECT_EQ(st.droppedNonFinite, 0u)
      << "NaN/inf/negative values were computed (and kept off the film)";
  EXPECT_TRUE(st.visibleFraction >= 0.0 && st.visibleFraction <= 1.0) << st.visibleFraction;
  EXPECT_LE(st.uniformVisible, st.uniformPaths);
  EXPECT_TRUE(finiteNonNegative(st.meanRadius)) << st.meanRadius;
  for (int c = 0; c < kChainCount; ++c) {
    const ChainReport& r = st.chains[c];
    if (!r.enabled) continue;
    SCOPED_TRACE("chain " + std::to_string(c));
    EXPECT_TRUE(finiteNonNegative(r.normalization)) << r.normalization;
    for (double b : r.normalizationHistory) EXPECT_TRUE(finiteNonNegative(b)) << b;
    EXPECT_EQ(r.normalizationHistory.size(), st.iterations);
    EXPECT_LE(r.acceptsIteration, r.proposalsIteration);
    EXPECT_LE(r.acceptsTotal, r.proposalsTotal);
    EXPECT_LE(r.samplesIteration, r.samplesTotal);
    EXPECT_EQ(r.misWeightsOutOfRange, 0u);
    if (r.misWeightMin <= r.misWeightMax) {
      EXPECT_GE(r.misWeightMin, 0.0);
      EXPECT_LE(r.misWeightMax, 1.0);
    }
    EXPECT_TRUE(r.mutationSize >= s.minMutation && r.mutationSize <= s.maxMutation)
        << r.mutationSize;
    EXPECT_TRUE(finiteNonNegative(r.splatWeight)) << r.splatWeight;
  }
  for (const ExchangeReport& x : st.exchanges) {
    EXPECT_LE(x.acceptsIteration, x.attemptsIteration);
    EXPECT_LE(x.acceptsTotal, x.attemptsTotal);
  }
  // The rates as the sidecar and the panels show them.
  const nlohmann::json j = toJson(st);
  for (const auto& chain : j["chains"])
    for (const char* key : {"acceptanceIteration", "acceptanceOverall"}) {
      const double rate = chain[key].get<double>();
      EXPECT_TRUE(rate >= 0.0 && rate <= 1.0) << key << " " << rate;
    }
}

}  // namespace quartet::test
