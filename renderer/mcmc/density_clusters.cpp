#include "mcmc/density_clusters.h"

#include <algorithm>
#include <cmath>

namespace quartet {

DensityClusters::DensityClusters(int width, int height, Settings settings)
    : width_(width), height_(height), settings_(settings) {
  nodes_.push_back(Node{0, 0, width, height});
}

int DensityClusters::leafOf(int x, int y) const {
  int n = 0;
  while (nodes_[n].child >= 0) {
    const Node& node = nodes_[n];
    const int mx = (node.x0 + node.x1) / 2, my = (node.y0 + node.y1) / 2;
    n = node.child + (x >= mx ? 1 : 0) + (y >= my ? 2 : 0);
  }
  return n;
}

void DensityClusters::accumulate(std::span<const double> psi, std::span<const float> area, Rng& rng) {
  for (Node& n : nodes_) n.psi = n.area = 0.0, n.newSamples = 0;
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x) {
      const size_t j = static_cast<size_t>(y) * width_ + x;
      if (!(area[j] > 0.f) || !std::isfinite(psi[j])) continue;
      Node& leaf = nodes_[leafOf(x, y)];
      leaf.psi += psi[j];
      leaf.area += area[j];
      if (psi[j] > 0.0) {
        ++leaf.newSamples;
        const int h = rng.uniform() < 0.5f ? 0 : 1;
        leaf.half[h][0] += psi[j];
        leaf.half[h][1] += area[j];
      }
    }
  const size_t count = nodes_.size();  // splits append nodes; they start next iteration
  for (size_t i = 0; i < count; ++i) {
    Node& n = nodes_[i];
    if (n.child >= 0 || !(n.area > 0.0)) continue;
    n.ratioSum += n.psi / n.area;
    ++n.iterations;
    n.samples += n.newSamples;
    maybeSplit(static_cast<int>(i));
  }
}

void DensityClusters::maybeSplit(int index) {
  const Node n = nodes_[index];
  if (n.samples < settings_.minSamples || n.x1 - n.x0 < 2 || n.y1 - n.y0 < 2) return;
  const double a = n.half[0][1] > 0 ? n.half[0][0] / n.half[0][1] : 0.0;
  const double b = n.half[1][1] > 0 ? n.half[1][0] / n.half[1][1] : 0.0;
  if (!(a > 0.0 && b > 0.0) || std::fabs(a - b) > settings_.agreement * 0.5 * (a + b)) return;
  const int mx = (n.x0 + n.x1) / 2, my = (n.y0 + n.y1) / 2;
  const int first = static_cast<int>(nodes_.size());
  nodes_[index].child = first;
  const int rects[4][4] = {{n.x0, n.y0, mx, my}, {mx, n.y0, n.x1, my}, {n.x0, my, mx, n.y1}, {mx, my, n.x1, n.y1}};
  for (const auto& r : rects) {
    Node c{r[0], r[1], r[2], r[3]};
    c.parent = index;
    nodes_.push_back(c);
  }
}

bool DensityClusters::densities(std::span<float> out, float* dMax) const {
  double maxD = 0.0;
  for (const Node& n : nodes_)
    if (n.hasData()) maxD = std::max(maxD, n.ratioSum / n.iterations);
  *dMax = static_cast<float>(maxD);
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x) {
      int n = leafOf(x, y);
      while (n >= 0 && !nodes_[n].hasData()) n = nodes_[n].parent;
      out[static_cast<size_t>(y) * width_ + x] =
          n >= 0 ? static_cast<float>(nodes_[n].ratioSum / nodes_[n].iterations) : static_cast<float>(maxD);
    }
  return maxD > 0.0;
}

size_t DensityClusters::leafCount() const {
  return static_cast<size_t>(std::count_if(nodes_.begin(), nodes_.end(), [](const Node& n) { return n.child < 0; }));
}

}  // namespace quartet
