#include "mesh_builder.h"

#include <cmath>
#include <numbers>
#include <utility>

namespace quartet::assetgen {

Box Box::fromMinMax(dvec3 lo, dvec3 hi) {
  Box b;
  b.centre = 0.5 * (lo + hi);
  b.halfExtents = 0.5 * (hi - lo);
  return b;
}

Box Box::yawedAbout(dvec3 pivot, double angle) const {
  const double c = std::cos(angle), s = std::sin(angle);
  auto turn = [&](dvec3 v) { return dvec3(c * v.x + s * v.z, v.y, -s * v.x + c * v.z); };
  Box b = *this;
  b.centre = pivot + turn(centre - pivot);
  for (dvec3& a : b.axes) a = turn(a);
  return b;
}

uint32_t MeshBuilder::addVertex(dvec3 p, dvec3 n, glm::dvec2 uv) {
  mesh_.positions.emplace_back(scale_ * p);
  mesh_.normals.emplace_back(n);
  mesh_.uvs.emplace_back(uv);
  return static_cast<uint32_t>(mesh_.positions.size() - 1);
}

void MeshBuilder::addTriangle(uint32_t a, uint32_t b, uint32_t c) {
  mesh_.indices.insert(mesh_.indices.end(), {a, b, c});
}

void MeshBuilder::addQuad(dvec3 p0, dvec3 p1, dvec3 p2, dvec3 p3) {
  const dvec3 n = glm::normalize(glm::cross(p1 - p0, p2 - p0));
  const uint32_t a = addVertex(p0, n, {0, 0});
  const uint32_t b = addVertex(p1, n, {1, 0});
  const uint32_t c = addVertex(p2, n, {1, 1});
  const uint32_t d = addVertex(p3, n, {0, 1});
  mesh_.indices.insert(mesh_.indices.end(), {a, b, c, a, c, d});
}

void MeshBuilder::addRect(dvec3 centre, dvec3 u, dvec3 v) {
  addQuad(centre - u - v, centre + u - v, centre + u + v, centre - u + v);
}

void MeshBuilder::addBox(const Box& box, Facing facing, uint8_t faces) {
  // Corners are computed once so that faces meeting at an edge share bit-identical vertices.
  dvec3 corner[2][2][2];
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 2; ++k)
        corner[i][j][k] = box.centre + (i ? 1.0 : -1.0) * box.halfExtents.x * box.axes[0] +
                          (j ? 1.0 : -1.0) * box.halfExtents.y * box.axes[1] +
                          (k ? 1.0 : -1.0) * box.halfExtents.z * box.axes[2];
  for (int axis = 0; axis < 3; ++axis) {
    for (int side = 1; side >= 0; --side) {
      const uint8_t bit = static_cast<uint8_t>(1u << (2 * axis + (side ? 0 : 1)));
      if (!(faces & bit)) continue;
      // cross(e[axis+1], e[axis+2]) = e[axis] for a right-handed frame; swapping the tangents
      // gives the negative face, so (−,−) (+,−) (+,+) (−,+) is counter-clockwise from outside.
      int t1 = (axis + 1) % 3, t2 = (axis + 2) % 3;
      if (!side) std::swap(t1, t2);
      dvec3 quad[4];
      const int signs[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
      for (int q = 0; q < 4; ++q) {
        int idx[3];
        idx[axis] = side;
        idx[t1] = signs[q][0];
        idx[t2] = signs[q][1];
        quad[q] = corner[idx[0]][idx[1]][idx[2]];
      }
      if (facing == Facing::Outward)
        addQuad(quad[0], quad[1], quad[2], quad[3]);
      else
        addQuad(quad[0], quad[3], quad[2], quad[1]);
    }
  }
}

void MeshBuilder::addUvSphere(dvec3 centre, double radius, int segments, int rings, Facing facing) {
  // Unit direction at polar angle θ = π·ring/rings from +y and azimuth φ = 2π·segment/segments.
  // The poles and the seam reuse exact values so the surface is closed after rounding to float.
  auto direction = [&](int ring, int segment) {
    if (ring == 0) return dvec3(0, 1, 0);
    if (ring == rings) return dvec3(0, -1, 0);
    const double theta = std::numbers::pi * ring / rings;
    const double phi = 2.0 * std::numbers::pi * (segment % segments) / segments;
    return dvec3(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
  };
  const double normalSign = facing == Facing::Outward ? 1.0 : -1.0;
  const uint32_t first = static_cast<uint32_t>(mesh_.positions.size());
  for (int ring = 0; ring <= rings; ++ring) {
    for (int segment = 0; segment <= segments; ++segment) {
      const dvec3 d = direction(ring, segment);
      // Pole vertices sit mid-segment in u so each pole triangle gets an undistorted texel fan.
      const bool pole = ring == 0 || ring == rings;
      const double u = (segment + (pole ? 0.5 : 0.0)) / segments;
      addVertex(centre + radius * d, normalSign * d, {u, double(ring) / rings});
    }
  }
  auto vertex = [&](int ring, int segment) {
    return first + static_cast<uint32_t>(ring * (segments + 1) + segment);
  };
  // With P(θ, φ) as above, cross(∂P/∂φ, ∂P/∂θ) = sin θ · P points outward, so (a, b, d) and
  // (a, d, c) — b one step in φ, c one step in θ — wind outward; the pole rows lose the
  // triangle whose two vertices coincide.
  auto emit = [&](uint32_t p, uint32_t q, uint32_t r) {
    if (facing == Facing::Outward)
      mesh_.indices.insert(mesh_.indices.end(), {p, q, r});
    else
      mesh_.indices.insert(mesh_.indices.end(), {p, r, q});
  };
  for (int ring = 0; ring < rings; ++ring) {
    for (int segment = 0; segment < segments; ++segment) {
      const uint32_t a = vertex(ring, segment), b = vertex(ring, segment + 1);
      const uint32_t c = vertex(ring + 1, segment), d = vertex(ring + 1, segment + 1);
      if (ring != 0) emit(a, b, d);
      if (ring != rings - 1) emit(a, d, c);
    }
  }
}

}  // namespace quartet::assetgen
