#pragma once
// D_uni, the density of uniformly traced photons around each measurement point (method.md §3.1
// (recon)), estimated on an adaptive image-space quadtree of measurement-point clusters: a
// cluster's density is the mean over iterations of Σ_{j∈C} Ψ_j / Σ_{j∈C} A_j, with Ψ_j the
// uniform-equivalent deposits per emitted path at j (from chains L0–L2) and A_j = π r_j².
// A leaf splits into its four quadrants once it holds ≥ minSamples samples and two random halves
// of them agree within `agreement`; until a child has data it reads its parent's estimate.
// A pixel without any data gets D_max, so σ_D treats unexplored regions as sparse.
#include <cstdint>
#include <span>
#include <vector>

#include "sampling/rng.h"

namespace quartet {

class DensityClusters {
 public:
  struct Settings {
    uint64_t minSamples = 10000;
    double agreement = 0.05;
  };

  DensityClusters(int width, int height) : DensityClusters(width, height, Settings{}) {}
  DensityClusters(int width, int height, Settings settings);

  // Adds one iteration: psi[j] and area[j] per pixel; pixels with area ≤ 0 (no valid point)
  // are skipped. `rng` assigns each sample to a half for the split test.
  void accumulate(std::span<const double> psi, std::span<const float> area, Rng& rng);

  // D_uni per pixel and D_max (the largest cluster density); false while no cluster has data.
  bool densities(std::span<float> out, float* dMax) const;

  size_t leafCount() const;
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  struct Node {
    int x0, y0, x1, y1;       // pixel rectangle [x0, x1) × [y0, y1)
    int32_t child = -1;       // index of the first of four children, −1 for a leaf
    int32_t parent = -1;
    double ratioSum = 0.0;    // Σ over iterations of ΣΨ/ΣA
    uint64_t iterations = 0;  // iterations with data
    uint64_t samples = 0;     // pixel-iterations with Ψ > 0
    double half[2][2] = {{0, 0}, {0, 0}};  // [half][Ψ, A] for the split test
    // this iteration's sums
    double psi = 0.0, area = 0.0;
    uint64_t newSamples = 0;
    bool hasData() const { return iterations > 0; }
  };

  int leafOf(int x, int y) const;
  void maybeSplit(int node);

  int width_, height_;
  Settings settings_;
  std::vector<Node> nodes_;
};

}  // namespace quartet
