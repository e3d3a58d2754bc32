#pragma once
// D_uni, the density of uniformly traced photons around each measurement point (method.md §3.1,
// the left factor of the paper's Eq. 11), estimated on a hierarchy of measurement-point
// clusters built once, up front, as the paper builds it:
//  - World (default): a median kd-tree over the measurement points' 3D positions, so a cluster
//    is a patch of surface, whichever pixels see it (through a mirror or glass too).
//  - Image: the same tree over pixel centres (an image-space partition), kept as an option.
// Every node keeps its statistics over all iterations: Σ Ψ (split into two halves, each splat
// drawn into one at random), Σ A and the number of photon splats. A node's density is
// ΣΨ / ΣA. The root is used first; a node's two children are used instead of it once each holds
// ≥ minSplats splats and each child's halves agree within `agreement` (progressive splitting).
// A point reads the deepest node in use above its leaf. No data anywhere (ΣΨ = 0 at the root)
// means no estimate: the caller uses σ_D = 1. A node in use always has data, so a cluster that
// has seen no uniform photon never gets D = 0, the *maximum* importance 1/ε_D (method.md: no data
// → D_max, the minimum importance).
#include <cstdint>
#include <cstring>
#include <span>
#include <vector>

#include "math/vec.h"

namespace quartet {

enum class ClusterSpace : uint8_t { World, Image };

// The clusters' keys read in place: a span of positions, or one vec3 field of an array of
// structs (the measurement points' positions, without a 12-B-per-pixel copy).
class KeyView {
 public:
  KeyView(std::span<const vec3> keys)  // NOLINT: a span is a view of keys
      : base_(reinterpret_cast<const unsigned char*>(keys.data())),
        stride_(sizeof(vec3)),
        count_(keys.size()) {}
  KeyView(const std::vector<vec3>& keys)  // NOLINT: as the span
      : KeyView(std::span<const vec3>(keys)) {}
  KeyView(const vec3* first, size_t stride, size_t count)
      : base_(reinterpret_cast<const unsigned char*>(first)), stride_(stride), count_(count) {}
  vec3 operator[](size_t i) const {
    vec3 v;
    std::memcpy(&v, base_ + i * stride_, sizeof v);
    return v;
  }
  size_t size() const { return count_; }

 private:
  const unsigned char* base_;
  size_t stride_, count_;
};

class DensityClusters {
 public:
  struct Settings {
    uint64_t minSplats = 10000;
    double agreement = 0.05;
    uint32_t leafPoints = 8;  // the tree stops splitting at this many points per node
  };

  DensityClusters() = default;
  explicit DensityClusters(Settings s) : settings_(s) {}

  // Builds the hierarchy over keys[j] for the pixels with valid[j] (World: positions; Image:
  // pixel centres, see imageKeys), in parallel in the caller's arena; the tree is the same
  // whatever the thread count. Clears all statistics.
  void build(KeyView keys, std::span<const uint8_t> valid);
  bool built() const { return !nodes_.empty(); }

  // This iteration's leaf per pixel: by descending the tree with keys[j]; −1 where !valid[j].
  void assign(KeyView keys, std::span<const uint8_t> valid);

  // Adds one iteration (after assign): Ψ's two halves, the photon splats and A_j per pixel.
  // Pixels with area ≤ 0 are skipped, leaves whose summed Ψ is not finite too. Then activates
  // children that qualify.
  void accumulate(std::span<const float> psiHalf0, std::span<const float> psiHalf1,
                  std::span<const uint32_t> splats, std::span<const float> area);

  // The same from one iteration's sums per leaf, indexed by node (what a pixel of leaves()
  // contributed goes to its leaf), and A_j per pixel. A leaf whose Ψ is not finite adds nothing
  // (nor its area).
  void accumulateLeafSums(std::span<const float> psiHalf0, std::span<const float> psiHalf1,
                          std::span<const uint64_t> splats, std::span<const float> area);
  // This iteration's leaf of each pixel (after assign; −1 where none).
  std::span<const int32_t> leaves() const { return leaf_; }

  // D_uni per pixel from the deepest node in use above its leaf (0 where unassigned) and D_max
  // over the assigned pixels; false while the root has no data.
  bool densities(std::span<float> out, float* dMax) const;

  size_t nodeCount() const { return nodes_.size(); }
  size_t clustersInUse() const;  // nodes in use that have no child in use: the partition

  static std::vector<vec3> imageKeys(int width, int height);

 private:
  struct Node {  // 48 bytes: the small members first, so they pack into one 16-byte run
    int32_t parent = -1;
    int32_t child = -1;  // first of two consecutive children; −1 for a leaf
    float split = 0.f;   // key[axis] < split → first child
    uint8_t axis = 0;
    bool inUse = false;
    double psi[2] = {0.0, 0.0};
    double area = 0.0;
    uint64_t splats = 0;
    double density() const { return area > 0.0 ? (psi[0] + psi[1]) / area : 0.0; }
  };
  static_assert(sizeof(Node) == 48);

  struct Split {
    uint32_t cut = 0;  // index[begin, cut) goes to the first child; 0 when the range is a leaf
    float split = 0.f;
    uint8_t axis = 0;
  };
  // The median split of index[begin, end) along its widest axis (reorders that range only).
  Split splitRange(std::vector<uint32_t>& index, uint32_t begin, uint32_t end,
                   const KeyView& keys) const;
  bool qualifies(const Node& n) const;

  Settings settings_;
  std::vector<Node> nodes_;
  std::vector<int32_t> leaf_;
  std::vector<double> nodeArea_;  // accumulateLeafSums' scratch
};

}  // namespace quartet
