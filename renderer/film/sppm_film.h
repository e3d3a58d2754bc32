#pragma once
// Per-pixel progressive photon mapping state (Hachisuka & Jensen 2009) fed by any photon
// method: method.md §2.7. Radii shrink by α per iteration where photons arrived; τ is the flux
// sum rescaled with the disc; N_e counts emitted (uniform-equivalent) light paths, N_ref = M per
// iteration. Direct light from the camera pass is averaged separately.
#include <cstdint>
#include <span>
#include <vector>

#include "math/overwrite_allocator.h"
#include "math/vec.h"

namespace quartet {

struct SppmPixel {
  double n = 0.0;  // accumulated photon count N (α-reduced)
  // r, in double like τ: both are rescaled every iteration, and a float r stops shrinking once
  // the step (1/α − 1)/(2i) falls below half an ulp (i ≈ 3.6e6 at α = 0.7, 1e5 at α = 0.99)
  // while τ keeps shrinking, so the estimate τ/(π r² N_e) would drift low.
  double radius = 0.0;
  dvec3 tau{0.0};        // τ
  dvec3 directSum{0.0};  // Σ over iterations of the camera pass's direct/emitted term
};

class SppmFilm {
 public:
  SppmFilm(int width, int height)
      : width_(width), height_(height), pixels_(static_cast<size_t>(width) * height, SppmPixel{}) {}

  int width() const { return width_; }
  int height() const { return height_; }
  uint64_t iterations() const { return iterations_; }
  double emittedPaths() const { return emitted_; }
  std::span<const SppmPixel> pixels() const { return pixels_; }
  bool radiiInitialized() const { return radiiInitialized_; }

  // First iteration only: r_0 = s0 × pixel footprint (method.md §2.1). Pixels without a valid
  // footprint (escaped camera rays) take the mean of the valid ones so a later valid point has
  // a sensible disc.
  void initializeRadii(std::span<const float> footprint, float s0) {
    double sum = 0.0;
    size_t count = 0;
    for (float f : footprint)
      if (f > 0.f && std::isfinite(f)) sum += f, ++count;
    const float fallback = count ? static_cast<float>(sum / count) : 1e-3f;
    for (size_t i = 0; i < pixels_.size(); ++i) {
      const float f = footprint[i] > 0.f && std::isfinite(footprint[i]) ? footprint[i] : fallback;
      pixels_[i].radius = static_cast<double>(s0 * f);
    }
    radiiInitialized_ = true;
  }

  std::vector<float> radii() const {
    std::vector<float> r(pixels_.size());
    for (size_t i = 0; i < r.size(); ++i) r[i] = static_cast<float>(pixels_[i].radius);
    return r;
  }

  // One iteration's update. phiHat[j]: flux per emitted light path deposited at pixel j's point
  // (Σ_c b_c/N_c Φ_{c,j}; one iteration's, so float, added to the double τ); photons[j]: M_j,
  // distinct light paths that deposited there; photonsPerIteration: M, the light paths the
  // iteration traced (added to N_e); direct[j]: this iteration's direct and emitted radiance.
  // perChain (optional, one span per chain, summing to phiHat) keeps each chain's share of τ under
  // the same radius schedule, for the viewer's per-chain contribution view.
  void update(std::span<const vec3> phiHat, std::span<const uint32_t> photons,
              double photonsPerIteration, double alpha, std::span<const vec3> direct,
              std::span<const std::vector<dvec3>> perChain = {}) {
    beginUpdate(perChain.size());
    updatePixels(0, pixels_.size(), phiHat, photons, photonsPerIteration, alpha, direct, perChain);
    finishUpdate(photonsPerIteration);
  }

  // The same update in parts, so a caller can split the image over threads: beginUpdate once,
  // updatePixels over ranges that cover every pixel once (each pixel's update reads and writes
  // only its own state, so the ranges may run concurrently), then finishUpdate once.
  void beginUpdate(size_t chains) {
    if (chains > 0 && chainTau_.size() != chains)
      chainTau_.assign(chains, std::vector<dvec3>(pixels_.size(), dvec3(0.0)));
  }
  void updatePixels(size_t begin, size_t end, std::span<const vec3> phiHat,
                    std::span<const uint32_t> photons, double photonsPerIteration, double alpha,
                    std::span<const vec3> direct, std::span<const std::vector<dvec3>> perChain) {
    for (size_t j = begin; j < end; ++j) {
      SppmPixel& p = pixels_[j];
      const double m = photons[j];
      if (m > 0.0) {
        const double shrink = shrinkOf(p, m, alpha);
        for (size_t c = 0; c < perChain.size(); ++c)
          chainTau_[c][j] = (chainTau_[c][j] + photonsPerIteration * perChain[c][j]) * shrink;
      }
      p = updated(p, dvec3(phiHat[j]), m, photonsPerIteration, alpha, direct[j]);
    }
  }
  void finishUpdate(double photonsPerIteration) {
    emitted_ += photonsPerIteration;
    ++iterations_;
  }

  // radiance() as it would be after update(phiHat, photons, photonsPerIteration, alpha, direct),
  // the film left as it is: the viewer's running estimate of an iteration in flight (photons may be
  // fractional, extrapolated to the whole pass).
  std::vector<float> tentativeRadiance(std::span<const dvec3> phiHat,
                                       std::span<const double> photons, double photonsPerIteration,
                                       double alpha, std::span<const vec3> direct) const {
    std::vector<float> out(pixels_.size() * 3, 0.f);
    const double emitted = emitted_ + photonsPerIteration;
    const uint64_t iterations = iterations_ + 1;
    for (size_t j = 0; j < pixels_.size(); ++j) {
      const dvec3 l = radianceOf(
          updated(pixels_[j], phiHat[j], photons[j], photonsPerIteration, alpha, direct[j]),
          emitted, iterations);
      for (int c = 0; c < 3; ++c) out[3 * j + c] = static_cast<float>(l[c]);
    }
    return out;
  }

  // Frees the per-chain τ (the viewer's per-chain view is off).
  void dropChainImages() { chainTau_ = {}; }

  // Chain c's share of the photon term τ_c/(π r² N_e) (no direct term), interleaved float RGB;
  // all zeros when the film was not given per-chain fluxes or c is out of range. When the
  // per-chain fluxes started after the first iteration, τ_c holds the iterations since then.
  std::vector<float> chainRadiance(size_t c) const {
    std::vector<float> out(pixels_.size() * 3, 0.f);
    if (c >= chainTau_.size() || emitted_ <= 0.0) return out;
    for (size_t j = 0; j < pixels_.size(); ++j) {
      const double area = 3.141592653589793 * pixels_[j].radius * pixels_[j].radius;
      if (!(area > 0.0)) continue;
      for (int k = 0; k < 3; ++k)
        out[3 * j + k] = static_cast<float>(chainTau_[c][j][k] / (area * emitted_));
    }
    return out;
  }

  // The photon term τ/(π r² N_e) alone (no direct term), as interleaved float RGB.
  std::vector<float> photonRadiance() const {
    std::vector<float> out(pixels_.size() * 3, 0.f);
    if (iterations_ == 0 || !(emitted_ > 0.0)) return out;
    for (size_t j = 0; j < pixels_.size(); ++j) {
      const double area = 3.141592653589793 * pixels_[j].radius * pixels_[j].radius;
      if (!(area > 0.0)) continue;
      for (int c = 0; c < 3; ++c)
        out[3 * j + c] = static_cast<float>(pixels_[j].tau[c] / (area * emitted_));
    }
    return out;
  }

  // L = τ/(π r² N_e) + mean direct term, as interleaved float RGB.
  std::vector<float> radiance() const {
    std::vector<float> out(pixels_.size() * 3, 0.f);
    if (iterations_ == 0) return out;
    for (size_t j = 0; j < pixels_.size(); ++j) {
      const dvec3 l = radianceOf(pixels_[j], emitted_, iterations_);
      for (int c = 0; c < 3; ++c) out[3 * j + c] = static_cast<float>(l[c]);
    }
    return out;
  }

 private:
  // r'²/r² = (N + αM)/(N + M) (Hachisuka & Jensen 2009).
  static double shrinkOf(const SppmPixel& p, double m, double alpha) {
    return (p.n + alpha * m) / (p.n + m);
  }
  // One pixel after an iteration's update (method.md §2.7).
  static SppmPixel updated(SppmPixel p, dvec3 phiHat, double m, double photonsPerIteration,
                           double alpha, vec3 direct) {
    p.directSum += dvec3(direct);
    if (!(m > 0.0)) return p;
    const double shrink = shrinkOf(p, m, alpha);
    p.tau = (p.tau + photonsPerIteration * phiHat) * shrink;
    p.radius *= std::sqrt(shrink);
    p.n += alpha * m;
    return p;
  }
  static dvec3 radianceOf(const SppmPixel& p, double emitted, uint64_t iterations) {
    const double area = 3.141592653589793 * p.radius * p.radius;
    const dvec3 photon = area > 0.0 && emitted > 0.0 ? p.tau / (area * emitted) : dvec3(0.0);
    return photon + p.directSum / double(iterations);
  }

  int width_, height_;
  // An OverwriteVector for its large-page allocation (math/overwrite_allocator.h), filled
  // with default pixels: 64 B per pixel faulted in 4 KiB pages cost ~40 ms at 512² here.
  OverwriteVector<SppmPixel> pixels_;
  std::vector<std::vector<dvec3>> chainTau_;  // per chain, when update() is given per-chain fluxes
  uint64_t iterations_ = 0;
  double emitted_ = 0.0;
  bool radiiInitialized_ = false;
};

}  // namespace quartet
