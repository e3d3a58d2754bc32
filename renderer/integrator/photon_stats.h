#pragma once
// What a photon method reports after each iteration: per chain, per
// exchange pair, and for the iteration as a whole. A plain struct, copied into the session's
// StatsSnapshot and written to PREFIX.json under "stats".
#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "mcmc/targets.h"

namespace quartet {

struct ChainReport {
  bool enabled = false;
  uint64_t samplesIteration = 0, samplesTotal = 0;  // N_c
  uint64_t proposalsIteration = 0, acceptsIteration = 0;
  uint64_t proposalsTotal = 0, acceptsTotal = 0;
  uint64_t staleSteps = 0;
  double mutationSize = 0.0;   // mean over replica sets
  double normalization = 0.0;  // b_c this iteration (0: unknown)
  std::vector<double> normalizationHistory;
  double splatWeight = 0.0;  // expected-value weight splatted, all iterations
  uint64_t splatsTotal = 0;  // records splatted, all iterations
  // Chain MIS weights applied, all iterations (min > max: none yet), and how many were outside
  // [0, 1] or NaN (must stay 0).
  double misWeightMin = std::numeric_limits<double>::infinity();
  double misWeightMax = -std::numeric_limits<double>::infinity();
  uint64_t misWeightsOutOfRange = 0;
};

struct ExchangeReport {
  uint64_t attemptsIteration = 0, acceptsIteration = 0;
  uint64_t attemptsTotal = 0, acceptsTotal = 0;
};

// chainSetup: the per-point importances, D_uni's clusters, re-evaluating and seeding the chains,
// between the grid and the light pass (which it was counted in before).
struct PhaseSeconds {
  double cameraPass = 0, gridBuild = 0, chainSetup = 0, lightPass = 0, filmUpdate = 0;
};

// The last iteration's hash grid (gather/hash_grid.h): what a slow gather is made of.
struct GridReport {
  uint32_t levels = 0, topLevel = 0;
  double cellSize = 0.0;  // the finest level's cell
  double insertionsPerPoint = 0.0;
  uint64_t tableBuckets = 0;
};

struct PhotonStats {
  std::string method;
  uint64_t iterations = 0;
  double elapsedSeconds = 0.0;
  uint64_t lightPaths = 0, deposits = 0;
  // Rays traced, all iterations: the light pass's (closest-hit only: a light sub-path traces no
  // shadow rays) and the camera pass's closest-hit and shadow rays (direct light).
  uint64_t lightPassRays = 0, cameraRays = 0, cameraShadowRays = 0;
  uint64_t lastIterationLightPassRays = 0, lastIterationDeposits = 0;
  uint64_t uniformPaths = 0, uniformVisible = 0;
  double visibleFraction = 0.0;  // of uniform paths, all iterations
  bool visiblePathFound = false;
  uint64_t validPoints = 0;  // this iteration
  double meanRadius = 0.0;
  // The initial radius (initial_radius.h): s0 used, whether the probe chose it, and the probe's
  // expected photons per iteration at the median point for s0 = 1.
  double radiusScale = 0.0;
  bool radiusScaleAutomatic = false;
  double probeMedianPhotons = 0.0;
  int directSamples = 1;  // NEE samples per point in the last iteration
  uint64_t droppedNonFinite = 0;
  std::array<ChainReport, kChainCount> chains{};
  std::array<ExchangeReport, kChainCount - 1> exchanges{};  // L0–L1, L1–L2, L2–L3 (or next enabled)
  PhaseSeconds phaseIteration, phaseTotal;
  GridReport grid;
};

nlohmann::json toJson(const PhotonStats& s);

}  // namespace quartet
