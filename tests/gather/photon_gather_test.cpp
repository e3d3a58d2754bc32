// The hit-set test's individual conditions (method.md §1) and a photon's contribution.
#include <gtest/gtest.h>

#include <cmath>

#include "../camera/point_record.h"
#include "gather/photon_gather.h"
#include "material/bsdf.h"

namespace quartet {
namespace {

using test::PointRecord;

// A Lambertian measurement point at the origin on the plane z = 0, seen from +z.
PointRecord lambertPoint(bool cameraOnFront = true) {
  PointRecord m;
  m.p = vec3(0.f);
  m.ng = vec3(0.f, 0.f, 1.f);
  m.ns = m.ng;
  m.frontFace = cameraOnFront;
  m.wo = glm::normalize(vec3(0.3f, 0.1f, cameraOnFront ? 1.f : -1.f));
  m.bsdf.kind = MaterialKind::Diffuse;
  m.bsdf.baseColor = vec3(0.5f, 0.25f, 1.f);
  m.bsdf.specularFactor = 0.f;
  m.weight = vec3(1.f, 0.5f, 2.f);
  m.valid = true;
  return m;
}

// The hit-set test on m packed as the camera pass packs it, with radius r.
bool inHitSet(PointRecord m, float r, vec3 photonPos, vec3 photonNg, int k, int maxDepth) {
  m.radius = r;
  return inHitSet(test::packPoint(m), 0, photonPos, photonNg, k, maxDepth);
}
vec3 photonContribution(const PointRecord& m, vec3 wi, vec3 beta) {
  return photonContribution(test::packPoint(m), 0, wi, beta);
}
vec3 facingNormalOf(const PointRecord& m) {
  return test::packPoint(m).keys[0].facingNormal;
}

TEST(HitSet, RadiusIsStrict) {
  const PointRecord m = lambertPoint();
  const vec3 up(0.f, 0.f, 1.f);
  EXPECT_TRUE(inHitSet(m, 0.1f, vec3(0.099f, 0.f, 0.f), up, 1, 5));
  EXPECT_FALSE(inHitSet(m, 0.1f, vec3(0.1f, 0.f, 0.f), up, 1, 5));
  EXPECT_FALSE(inHitSet(m, 0.f, vec3(0.f), up, 1, 5));  // a zero radius holds nothing
}

TEST(HitSet, SameSideOfOneSurfacePassesOppositeSidesOfAThinWallFail) {
  const vec3 up(0.f, 0.f, 1.f);
  // Camera in front: a photon arriving from the front (incoming direction +z side) passes.
  const PointRecord front = lambertPoint(true);
  EXPECT_TRUE(inHitSet(front, 0.1f, vec3(0.01f, 0.f, 0.f), facingNormal(up, up), 1, 5));
  // The photon lit the back of a thin wall 1 mm behind: its facing normal is −z.
  EXPECT_FALSE(inHitSet(front, 0.1f, vec3(0.f, 0.f, -1e-3f), facingNormal(-up, -up), 1, 5));
  // Same wall with the geometric normal wound the other way: only the facing sides matter.
  EXPECT_FALSE(inHitSet(front, 0.1f, vec3(0.f, 0.f, -1e-3f), facingNormal(up, -up), 1, 5));
  // A double-sided surface seen from the back, lit from the back: passes.
  const PointRecord back = lambertPoint(false);
  EXPECT_EQ(facingNormalOf(back), -up);
  EXPECT_TRUE(inHitSet(back, 0.1f, vec3(0.01f, 0.f, 0.f), facingNormal(up, -up), 1, 5));
  EXPECT_FALSE(inHitSet(back, 0.1f, vec3(0.01f, 0.f, 0.f), facingNormal(up, up), 1, 5));
  // Normals closer than 0.1 in cosine (a corner) fail.
  const vec3 tilted = glm::normalize(vec3(1.f, 0.f, 0.05f));
  EXPECT_FALSE(inHitSet(front, 0.1f, vec3(0.01f, 0.f, 0.f), tilted, 1, 5));
  // A transmitting point accepts light from its back side.
  PointRecord glass = front;
  glass.transmits = true;
  EXPECT_TRUE(inHitSet(glass, 0.1f, vec3(0.f, 0.f, -1e-3f), -up, 1, 5));
}

// The kernel is a disc (hit_key.h): on a flat point (κ = 0) a photon off the tangent plane by
// more than r/20 is rejected even inside the ball — a photon on the inner floor of a box with
// 2 cm walls, seen from the floor beside it with r = 0.2 m (10× the wall) — while on a sphere
// of radius R ≥ r through the point every photon of the ball is kept, up to the r/2 cap.
TEST(HitSet, KernelIsADiscAroundTheTangentPlane) {
  const PointRecord m = lambertPoint();
  ASSERT_EQ(m.curvature.curvature, 0.f);
  const vec3 up(0.f, 0.f, 1.f);
  EXPECT_TRUE(inHitSet(m, 0.1f, vec3(0.01f, 0.f, 0.0049f), up, 1, 5));
  EXPECT_FALSE(inHitSet(m, 0.1f, vec3(0.01f, 0.f, 0.0051f), up, 1, 5));
  EXPECT_FALSE(inHitSet(m, 0.1f, vec3(0.01f, 0.f, -0.006f), up, 1, 5));
  EXPECT_FALSE(inHitSet(m, 0.2f, vec3(0.05f, 0.f, 0.02f), up, 1, 5));
  // Photons lie on the tessellation (edge e) of a sphere of radius R tangent at the origin
  // (centre (0, 0, −R)); one at chord distance c from the origin is c²/(2R) below the plane.
  for (const float R : {0.1f, 0.3f, 1.f, 10.f}) {
    PointRecord curved = m;
    curved.curvature = {1.f / R, 0.1f * R};
    const float r = 0.1f, c = 0.99f * r;
    const float depth = c * c / (2.f * R), x = std::sqrt(std::max(0.f, c * c - depth * depth));
    const vec3 onSphere(x, 0.f, -depth);
    ASSERT_LT(glm::length(onSphere), r);
    EXPECT_TRUE(inHitSet(curved, r, onSphere, glm::normalize(onSphere - vec3(0.f, 0.f, -R)), 1, 5))
        << "R " << R;
    // ... and its own thickness still rejects a parallel surface farther than the bend.
    const float h = r * discThicknessFraction(r, curved.curvature);
    EXPECT_FALSE(inHitSet(curved, r, vec3(0.f, 0.f, 1.01f * h), up, 1, 5)) << "R " << R;
  }
}

TEST(HitSet, DepthBudgetCountsCameraDeltaBounces) {
  PointRecord m = lambertPoint();
  m.deltaDepth = 2;
  const vec3 up(0.f, 0.f, 1.f);
  EXPECT_TRUE(inHitSet(m, 0.1f, vec3(0.f), up, 3, 5));
  EXPECT_FALSE(inHitSet(m, 0.1f, vec3(0.f), up, 4, 5));
  m.valid = false;
  EXPECT_FALSE(inHitSet(m, 0.1f, vec3(0.f), up, 1, 5));
}

TEST(PhotonContribution, LambertIsWeightTimesAlbedoOverPiTimesFlux) {
  const PointRecord m = lambertPoint();
  const vec3 wi = glm::normalize(vec3(-0.5f, 0.2f, 0.4f));
  const vec3 beta(2.f, 3.f, 4.f);
  const vec3 c = photonContribution(m, wi, beta);
  const vec3 expected = m.weight * m.bsdf.baseColor * kInvPi * beta;
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(c[i], expected[i], 1e-5f * expected[i]);
  // A photon from below an opaque surface contributes nothing (the leak rule).
  EXPECT_EQ(photonContribution(m, vec3(wi.x, wi.y, -wi.z), beta), vec3(0.f));
}

// A double-sided surface seen from its back (frontFace false): the point's ng is minus its
// facing normal, which the leak rule needs; the term is the same Lambert value from that side,
// and nothing from the camera's opposite side.
TEST(PhotonContribution, BackFaceSeenAndLitFromBehind) {
  PointRecord m = lambertPoint(false);
  m.ns = m.ng;  // ns on ng's side, as the camera pass stores it
  const vec3 wi = glm::normalize(vec3(-0.5f, 0.2f, -0.4f));  // from the camera's side (−z)
  const vec3 beta(2.f, 3.f, 4.f);
  const vec3 c = photonContribution(m, wi, beta);
  const vec3 expected = m.weight * m.bsdf.baseColor * kInvPi * beta;
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(c[i], expected[i], 1e-5f * expected[i]);
  EXPECT_EQ(photonContribution(m, vec3(wi.x, wi.y, -wi.z), beta), vec3(0.f));
}

// With a shading normal tilted from ng the term is W f |wi·ns|/|wi·ng| β: flux per geometric
// area turned into the shading-normal irradiance the path tracer integrates.
TEST(PhotonContribution, ShadingNormalFactor) {
  PointRecord m = lambertPoint();
  m.ns = glm::normalize(vec3(0.2f, 0.f, 1.f));
  m.wo = glm::normalize(vec3(0.f, 0.3f, 1.f));
  const vec3 wi = glm::normalize(vec3(-0.6f, 0.1f, 0.5f));
  const vec3 beta(1.f);
  const Frame shading = Frame::fromNormal(m.ns);
  const vec3 f =
      bsdfEval(m.bsdf, shading.toLocal(m.wo), shading.toLocal(wi), TransportMode::Radiance);
  const float ratio = std::fabs(glm::dot(wi, m.ns)) / std::fabs(glm::dot(wi, m.ng));
  const vec3 expected = m.weight * f * ratio;
  const vec3 c = photonContribution(m, wi, beta);
  ASSERT_GT(std::fabs(ratio - 1.f), 0.05f);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(c[i], expected[i], 1e-5f * expected[i]);
}

}  // namespace
}  // namespace quartet
