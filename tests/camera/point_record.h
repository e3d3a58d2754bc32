#pragma once
// A measurement point unpacked from its three records (HitKey, MeasurementPoint, PointFootprint
// and its material's constants: camera/measurement_points.h), so that tests can state or build
// one whole, and pack a list of them into MeasurementPoints the way the camera pass lays them out.
#include <span>
#include <vector>

#include "camera/measurement_points.h"

namespace quartet::test {

struct PointRecord {
  bool valid = false;
  int deltaDepth = 0;
  bool transmits = false;
  bool frontFace = true;
  vec3 p{0.f};
  vec3 ng{0.f, 0.f, 1.f};
  vec3 ns{0.f, 0.f, 1.f};
  vec3 wo{0.f};
  vec3 weight{0.f};
  BsdfParams bsdf;  // metallic as stored: a multiple of 1/65535
  SurfaceCurvature curvature;
  uint16_t material = 0;
  float footprint = 0.f;       // 0 when the pass kept no footprints
  float errorMagnitude = 1.f;  // 1 when the pass kept no footprints
  float radius = 0.f;          // the key's r_j
};

inline PointRecord pointRecord(const MeasurementPoints& mps, size_t j) {
  const HitKey& k = mps.keys[j];
  const MeasurementPoint& m = mps.points[j];
  PointRecord r;
  r.valid = k.valid;
  r.deltaDepth = k.deltaDepth;
  r.transmits = k.transmits;
  r.frontFace = k.frontFace;
  r.p = k.p;
  r.ng = k.geometricNormal();
  r.ns = m.ns;
  r.wo = m.wo;
  r.weight = m.weight;
  if (m.material < mps.materials.size()) r.bsdf = mps.bsdf(j);
  r.curvature = m.curvature;
  r.material = m.material;
  if (j < mps.footprints.size()) {
    r.footprint = mps.footprints[j].radius;
    r.errorMagnitude = mps.footprints[j].errorMagnitude;
  }
  r.radius = k.radius;
  return r;
}

// The index of bsdf's constants in mps->materials, added when new.
inline uint16_t materialOf(MeasurementPoints* mps, const BsdfParams& bsdf) {
  for (size_t i = 0; i < mps->materials.size(); ++i) {
    const BsdfParams& c = mps->materials[i];
    if (c.kind == bsdf.kind && c.eta == bsdf.eta && c.specularFactor == bsdf.specularFactor &&
        c.specularColor == bsdf.specularColor)
      return static_cast<uint16_t>(i);
  }
  mps->materials.push_back(bsdf);
  return static_cast<uint16_t>(mps->materials.size() - 1);
}

// A material per distinct set of BSDF constants, footprints kept, keys' radii set.
inline MeasurementPoints packPoints(std::span<const PointRecord> records, int width = 0) {
  MeasurementPoints mps;
  const int n = static_cast<int>(records.size());
  mps.resize(width > 0 ? width : n, width > 0 ? n / width : 1);
  mps.footprints.resize(records.size());
  for (size_t j = 0; j < records.size(); ++j) {
    const PointRecord& r = records[j];
    HitKey& k = mps.keys[j];
    k.p = r.p;
    k.facingNormal = r.frontFace ? r.ng : -r.ng;
    k.deltaDepth = static_cast<uint16_t>(r.deltaDepth) & 0x1fff;
    k.valid = r.valid;
    k.transmits = r.transmits;
    k.frontFace = r.frontFace;
    k.setRadius(r.radius, r.curvature);
    MeasurementPoint& m = mps.points[j];
    m.ns = r.ns;
    m.wo = r.wo;
    m.weight = r.weight;
    m.baseColor = r.bsdf.baseColor;
    m.alpha = r.bsdf.alpha;
    m.metallic = metallicUnorm(r.bsdf.metallic);
    m.curvature = r.curvature;
    m.material = materialOf(&mps, r.bsdf);
    mps.footprints[j] = {r.footprint, r.errorMagnitude};
  }
  return mps;
}

inline MeasurementPoints packPoint(const PointRecord& r) {
  return packPoints(std::span<const PointRecord>(&r, 1));
}

}  // namespace quartet::test
