#include "mcmc/density_clusters.h"

#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <cmath>

namespace quartet {

std::vector<vec3> DensityClusters::imageKeys(int width, int height) {
  std::vector<vec3> keys(static_cast<size_t>(width) * height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      keys[static_cast<size_t>(y) * width + x] = vec3(x + 0.5f, y + 0.5f, 0.f);
  return keys;
}

void DensityClusters::build(KeyView keys, std::span<const uint8_t> valid) {
  std::vector<uint32_t> index;
  index.reserve(keys.size());
  for (size_t j = 0; j < keys.size(); ++j)
    if (valid[j] && isFinite(keys[j])) index.push_back(static_cast<uint32_t>(j));
  // Counted first, so nodes_ is allocated once at its final size: grown by doubling and then
  // shrunk, the tree's transient reached 3× its size and was the photon methods' peak at
  // 1024² (issue 11's memory). A node's split depends only on its set of points, which the
  // counting pass's reordering keeps, so both passes make the same tree.
  size_t count = 1;
  buildNode<true>(0, index, 0, index.size(), keys, &count);
  nodes_.clear();
  nodes_.shrink_to_fit();
  nodes_.reserve(count);
  nodes_.resize(1);
  buildNode<false>(0, index, 0, index.size(), keys, nullptr);
  nodes_[0].inUse = true;
  leaf_.assign(keys.size(), -1);
}

template <bool kCount>
void DensityClusters::buildNode(int32_t self, std::vector<uint32_t>& index, size_t begin,
                                size_t end, const KeyView& keys, size_t* count) {
  if (end - begin <= settings_.leafPoints) return;
  vec3 lo(INFINITY), hi(-INFINITY);
  for (size_t i = begin; i < end; ++i)
    lo = glm::min(lo, keys[index[i]]), hi = glm::max(hi, keys[index[i]]);
  const vec3 extent = hi - lo;
  const int axis =
      extent.x >= extent.y && extent.x >= extent.z ? 0 : (extent.y >= extent.z ? 1 : 2);
  if (!(extent[axis] > 0.f)) return;  // coincident points: one cluster
  // Median split; points equal to the median go right, so the split value separates them.
  const size_t mid = begin + (end - begin) / 2;
  std::nth_element(index.begin() + begin, index.begin() + mid, index.begin() + end,
                   [&](uint32_t a, uint32_t b) { return keys[a][axis] < keys[b][axis]; });
  const float split = keys[index[mid]][axis];
  const auto first = std::partition(index.begin() + begin, index.begin() + end,
                                    [&](uint32_t a) { return keys[a][axis] < split; });
  const size_t cut = static_cast<size_t>(first - index.begin());
  if (cut == begin || cut == end) return;
  if constexpr (kCount) {
    *count += 2;
    buildNode<true>(-1, index, begin, cut, keys, count);
    buildNode<true>(-1, index, cut, end, keys, count);
  } else {
    const int32_t left = static_cast<int32_t>(nodes_.size());
    nodes_.resize(nodes_.size() + 2);  // children are consecutive and come after their parent
    nodes_[self].axis = static_cast<uint8_t>(axis);
    nodes_[self].split = split;
    nodes_[self].child = left;
    nodes_[left].parent = nodes_[left + 1].parent = self;
    buildNode<false>(left, index, begin, cut, keys, nullptr);
    buildNode<false>(left + 1, index, cut, end, keys, nullptr);
  }
}

void DensityClusters::assign(KeyView keys, std::span<const uint8_t> valid) {
  leaf_.assign(keys.size(), -1);
  if (nodes_.empty()) return;
  // Each pixel's descent is independent: in parallel (in the caller's arena).
  tbb::parallel_for(tbb::blocked_range<size_t>(0, keys.size(), 4096),
                    [&](const tbb::blocked_range<size_t>& r) {
                      for (size_t j = r.begin(); j != r.end(); ++j) {
                        const vec3 key = keys[j];
                        if (!valid[j] || !isFinite(key)) continue;
                        int32_t n = 0;
                        while (nodes_[n].child >= 0)
                          n = nodes_[n].child + (key[nodes_[n].axis] < nodes_[n].split ? 0 : 1);
                        leaf_[j] = n;
                      }
                    });
}

bool DensityClusters::qualifies(const Node& n) const {
  if (n.splats < settings_.minSplats || !(n.area > 0.0)) return false;
  const double a = n.psi[0], b = n.psi[1];
  return a > 0.0 && b > 0.0 && std::fabs(a - b) <= settings_.agreement * 0.5 * (a + b);
}

void DensityClusters::accumulate(std::span<const float> psiHalf0, std::span<const float> psiHalf1,
                                 std::span<const uint32_t> splats, std::span<const float> area) {
  std::vector<float> psi0(nodes_.size(), 0.f), psi1(nodes_.size(), 0.f);
  std::vector<uint64_t> count(nodes_.size(), 0);
  for (size_t j = 0; j < leaf_.size(); ++j) {
    if (leaf_[j] < 0 || !(area[j] > 0.f)) continue;
    psi0[leaf_[j]] += psiHalf0[j];
    psi1[leaf_[j]] += psiHalf1[j];
    count[leaf_[j]] += splats[j];
  }
  accumulateLeafSums(psi0, psi1, count, area);
}

void DensityClusters::accumulateLeafSums(std::span<const float> psiHalf0,
                                         std::span<const float> psiHalf1,
                                         std::span<const uint64_t> splats,
                                         std::span<const float> area) {
  nodeArea_.assign(nodes_.size(), 0.0);
  for (size_t j = 0; j < leaf_.size(); ++j)
    if (leaf_[j] >= 0 && area[j] > 0.f && std::isfinite(area[j])) nodeArea_[leaf_[j]] += area[j];
  // Each leaf's sums are added to it and to every ancestor, in double (a node's statistics
  // cover all iterations). A leaf whose Ψ is not finite adds nothing, its area neither, so D
  // stays a ratio of the same points' data.
  for (size_t leaf = 0; leaf < nodes_.size(); ++leaf) {
    if (nodes_[leaf].child >= 0) continue;  // pixels are assigned to leaves only
    const double p0 = psiHalf0[leaf], p1 = psiHalf1[leaf], a = nodeArea_[leaf];
    const uint64_t count = splats[leaf];
    if (!std::isfinite(p0) || !std::isfinite(p1)) continue;
    if (p0 == 0.0 && p1 == 0.0 && a == 0.0 && count == 0) continue;
    for (int32_t n = static_cast<int32_t>(leaf); n >= 0; n = nodes_[n].parent) {
      Node& node = nodes_[n];
      node.psi[0] += p0;
      node.psi[1] += p1;
      node.area += a;
      node.splats += count;
    }
  }
  // Children come after their parent, so one pass in index order cascades down the tree.
  for (Node& n : nodes_) {
    if (!n.inUse || n.child < 0) continue;
    Node& a = nodes_[n.child];
    Node& b = nodes_[n.child + 1];
    if (!a.inUse && qualifies(a) && qualifies(b)) a.inUse = b.inUse = true;
  }
}

bool DensityClusters::densities(std::span<float> out, float* dMax) const {
  *dMax = 0.f;
  std::fill(out.begin(), out.end(), 0.f);
  if (nodes_.empty() || !(nodes_[0].density() > 0.0)) return false;
  // In parallel (in the caller's arena); a maximum does not depend on the order.
  const double maxD = tbb::parallel_reduce(
      tbb::blocked_range<size_t>(0, leaf_.size(), 4096), 0.0,
      [&](const tbb::blocked_range<size_t>& r, double m) {
        for (size_t j = r.begin(); j != r.end(); ++j) {
          int32_t n = leaf_[j];
          if (n < 0) continue;
          while (!nodes_[n].inUse || !(nodes_[n].density() > 0.0))
            n = nodes_[n].parent;  // the root has data
          const double d = nodes_[n].density();
          out[j] = static_cast<float>(d);
          m = std::max(m, d);
        }
        return m;
      },
      [](double a, double b) { return std::max(a, b); });
  *dMax = static_cast<float>(maxD);
  return maxD > 0.0;
}

size_t DensityClusters::clustersInUse() const {
  size_t count = 0;
  for (const Node& n : nodes_)
    if (n.inUse && (n.child < 0 || !nodes_[n.child].inUse)) ++count;
  return count;
}

}  // namespace quartet
