// The defaults every chained method shares (README, "Where the defaults come from").
// Each was chosen by measurement on door-ajar, and none is a behaviour another test
// would notice if it drifted, so they are pinned here: a change must be deliberate, measured
// and written down in the README table, not a side effect.
#include <gtest/gtest.h>

#include "camera/measurement_points.h"
#include "integrator/path_tracer.h"
#include "integrator/photon_integrator.h"
#include "integrator/photon_methods.h"
#include "mcmc/replica_set.h"
#include "session/session_settings.h"

namespace quartet {
namespace {

TEST(Defaults, PhotonSettingsAreTheMeasuredOnes) {
  const PhotonSettings s;
  // Target acceptance 0.5 (the seed code's), not 0.234: −16% relMSE for rapt and fourchain.
  EXPECT_EQ(s.targetAcceptance, 0.5f);
  // Depth 100 with Russian roulette: 16 biased a two-room scene by −2.8% (path_depth.h).
  EXPECT_EQ(s.maxDepth, 100);
  // The radius and the direct-light samples are chosen per scene (initial_radius.h,
  // photon_iteration_steps.cpp): 0 means automatic.
  EXPECT_EQ(s.radiusScale, 0.f);
  EXPECT_EQ(s.directSamples, 0);
  // The heuristic is the method's own unless --mis says otherwise.
  EXPECT_FALSE(s.mis.has_value());
  EXPECT_EQ(s.clusterSpace, ClusterSpace::World);  // the paper's spatial D_uni clusters
  EXPECT_EQ(s.direct, DirectLight::NextEvent);
  // Lazy splatting: the same sums as seed Alg. 2's eager form up to rounding, 11% off
  // fourchain's light pass on glass-mirror-room; the chains' own default agrees.
  EXPECT_TRUE(s.lazySplat);
  EXPECT_EQ(ChainConfig{}.lazySplat, s.lazySplat);
}

// Balance for every method that splats more than one chain (fourchain: −15% relMSE against the
// power heuristic of seed Alg. 5); the ablation without MIS keeps its equal weights.
TEST(Defaults, EveryMultiChainMethodUsesTheBalanceHeuristic) {
  for (const PhotonMethod& m : kPhotonMethods) {
    int splatting = 0;
    for (bool s : m.splats) splatting += s;
    if (splatting < 2) continue;
    SCOPED_TRACE(std::string(m.name));
    EXPECT_EQ(m.mis, m.name == "fourchain-nomis" ? MisHeuristic::Off : MisHeuristic::Balance);
  }
}

// RAPT's schedule: a visible uniform sample replaces the visibility chain's next mutation.
TEST(Defaults, UniformSampleReplacesTheMutationAsInTheSeedCode) {
  EXPECT_TRUE(ChainConfig{}.uniformReplacesMutation);
}

// One depth bound for every estimator, so they converge to the same image: three settings
// structs that each carry their own default. The viewer's session holds a PhotonSettings, so its
// photon defaults are PhotonSettings' by construction (compared field by field before, which
// could not fail); what it chooses itself is the method.
TEST(Defaults, EveryEstimatorAndTheViewerShareThem) {
  EXPECT_EQ(PathTracerSettings{}.maxDepth, kDefaultMaxDepth);
  EXPECT_EQ(CameraPassSettings{}.maxDepth, kDefaultMaxDepth);
  EXPECT_EQ(PhotonSettings{}.maxDepth, kDefaultMaxDepth);
  EXPECT_EQ(SessionSettings{}.method, "fourchain");
}

}  // namespace
}  // namespace quartet
