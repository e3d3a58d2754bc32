#include "scene/gltf_cameras.h"

namespace quartet::gltf {

void addNodeCamera(Context& ctx, int node, const glm::dmat4& world) {
  const tinygltf::Node& n = ctx.model.nodes[node];
  if (n.camera < 0 || static_cast<size_t>(n.camera) >= ctx.model.cameras.size())
    ctx.fail(describeObject("node", node, n.name) + " refers to camera " +
             std::to_string(n.camera) + ", which does not exist");
  const tinygltf::Camera& gc = ctx.model.cameras[n.camera];
  const std::string what = describeObject("camera", n.camera, gc.name);
  if (gc.type == "orthographic") {
    ctx.warn(what + " is orthographic and was skipped (only perspective cameras are supported)");
    return;
  }
  if (gc.type != "perspective") ctx.fail(what + " has unknown type '" + gc.type + "'");

  Camera c;
  c.name = !gc.name.empty()  ? gc.name
           : !n.name.empty() ? n.name
                             : "camera " + std::to_string(n.camera);
  // glTF 2.0 §3.10.1: a camera looks down its local −z with +y up; scale is removed by
  // orthonormalising (Gram–Schmidt) the transformed axes.
  const glm::dmat3 linear(world);
  glm::dvec3 forward = linear * glm::dvec3(0.0, 0.0, -1.0);
  glm::dvec3 up = linear * glm::dvec3(0.0, 1.0, 0.0);
  const double forwardLength = glm::length(forward);
  if (forwardLength > 0.0) forward /= forwardLength;
  up -= glm::dot(up, forward) * forward;
  const double upLength = glm::length(up);
  if (!(forwardLength > 0.0) || !(upLength > 0.0) || !std::isfinite(forwardLength + upLength)) {
    ctx.warn(what + " has a singular node transform and was skipped");
    return;
  }
  up /= upLength;
  c.position = vec3(world * glm::dvec4(0.0, 0.0, 0.0, 1.0));
  c.forward = vec3(forward);
  c.up = vec3(up);
  c.right = vec3(glm::cross(forward, up));

  const auto& p = gc.perspective;
  if (p.yfov > 0.0 && p.yfov < 3.14159265358979323846) {
    c.yfov = static_cast<float>(p.yfov);
  } else {
    ctx.warn(what + ": yfov " + std::to_string(p.yfov) + " is outside (0, pi); " +
             std::to_string(c.yfov) + " used");
  }
  c.aspectRatio =
      p.aspectRatio > 0.0 && std::isfinite(p.aspectRatio) ? static_cast<float>(p.aspectRatio) : 0.f;
  c.znear = p.znear > 0.0 && std::isfinite(p.znear) ? static_cast<float>(p.znear) : 0.f;
  ctx.scene.cameras.push_back(c);
}

}  // namespace quartet::gltf
