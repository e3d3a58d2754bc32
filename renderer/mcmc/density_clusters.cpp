#include "mcmc/density_clusters.h"

#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <cmath>
#include <deque>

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

  // Level by level: the nodes of one level own disjoint ranges of `index`, so they are split in
  // parallel (in the caller's arena), and their children are numbered in the level's order —
  // children consecutive and after their parent, whatever the thread count. The topology grows
  // in a deque (no reallocation: grown by doubling and shrunk, a vector of nodes reached 3× the
  // tree's size and was the photon methods' peak memory at 1024²), and nodes_ is allocated
  // once at the end.
  struct Topology {
    int32_t parent = -1, child = -1;
    float split = 0.f;
    uint8_t axis = 0;
  };
  struct Pending {
    int32_t node;
    uint32_t begin, end;
  };
  std::deque<Topology> topology(1);
  std::vector<Pending> level{{0, 0, static_cast<uint32_t>(index.size())}}, next;
  std::vector<Split> splits;
  while (!level.empty()) {
    splits.assign(level.size(), Split{});
    tbb::parallel_for(tbb::blocked_range<size_t>(0, level.size(), 1),
                      [&](const tbb::blocked_range<size_t>& r) {
                        for (size_t i = r.begin(); i != r.end(); ++i)
                          splits[i] = splitRange(index, level[i].begin, level[i].end, keys);
                      });
    next.clear();
    for (size_t i = 0; i < level.size(); ++i) {
      if (splits[i].cut == 0) continue;
      const int32_t left = static_cast<int32_t>(topology.size());
      Topology& self = topology[static_cast<size_t>(level[i].node)];
      self.axis = splits[i].axis;
      self.split = splits[i].split;
      self.child = left;
      topology.push_back({level[i].node, -1, 0.f, 0});
      topology.push_back({level[i].node, -1, 0.f, 0});
      next.push_back({left, level[i].begin, splits[i].cut});
      next.push_back({left + 1, splits[i].cut, level[i].end});
    }
    level.swap(next);
  }
  std::vector<uint32_t>().swap(index);

  nodes_.clear();
  nodes_.shrink_to_fit();
  nodes_.resize(topology.size());
  for (size_t n = 0; n < topology.size(); ++n) {
    nodes_[n].parent = topology[n].parent;
    nodes_[n].child = topology[n].child;
    nodes_[n].split = topology[n].split;
    nodes_[n].axis = topology[n].axis;
  }
  nodes_[0].inUse = true;
  leaf_.assign(keys.size(), -1);
}

DensityClusters::Split DensityClusters::splitRange(std::vector<uint32_t>& index, uint32_t begin,
                                                   uint32_t end, const KeyView& keys) const {
  Split out;
  if (end - begin <= settings_.leafPoints) return out;
  vec3 lo(INFINITY), hi(-INFINITY);
  for (uint32_t i = begin; i < end; ++i)
    lo = glm::min(lo, keys[index[i]]), hi = glm::max(hi, keys[index[i]]);
  const vec3 extent = hi - lo;
  const int axis =
      extent.x >= extent.y && extent.x >= extent.z ? 0 : (extent.y >= extent.z ? 1 : 2);
  if (!(extent[axis] > 0.f)) return out;  // coincident points: one cluster
  // Median split; points equal to the median go right, so the split value separates them.
  const uint32_t mid = begin + (end - begin) / 2;
  std::nth_element(index.begin() + begin, index.begin() + mid, index.begin() + end,
                   [&](uint32_t a, uint32_t b) { return keys[a][axis] < keys[b][axis]; });
  const float split = keys[index[mid]][axis];
  const auto first = std::partition(index.begin() + begin, index.begin() + end,
                                    [&](uint32_t a) { return keys[a][axis] < split; });
  const auto cut = static_cast<uint32_t>(first - index.begin());
  if (cut == begin || cut == end) return out;
  out.cut = cut;
  out.split = split;
  out.axis = static_cast<uint8_t>(axis);
  return out;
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
