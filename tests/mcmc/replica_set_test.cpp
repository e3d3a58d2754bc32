// The replica-exchange machinery on a toy target family with known integrals (toy_targets.h).
// MCMC output is correlated, so every statistical check is made over independent runs (their
// sample mean and standard error), with 4σ tolerances: a false failure has probability ~6e-5.
#include <gtest/gtest.h>

#include <cmath>

#include "mcmc/replica_set.h"
#include "toy_targets.h"

namespace quartet {
namespace {

using toy::Evaluator;

struct RunResult {
  std::array<double, kChainCount> b{};  // normalizations from seed Alg. 4
  double estimate = 0;                  // Σ_c b_c/N_c Φ_c (seed Eq. 2)
  double density = 0;                   // Σ_{c≤2} b_c/N_c Ψ_c: estimates ∫V = b_1
  uint64_t rounds = 0, traced = 0;      // rounds of seed Alg. 1 run, light paths evaluated
  ReplicaCounters counters;
};

// The density estimate's MIS: the chains that feed D_uni (L0–L2) only (method.md §3.1).
ChainMisContext densityMisFor(ChainMisContext mis) {
  mis.samples[3] = 0.0;
  return mis;
}

ChainMisContext misFor(const ChainConfig& cfg, uint64_t rounds, MisHeuristic h) {
  ChainMisContext mis;
  mis.heuristic = h;
  for (int c = 0; c < kChainCount; ++c) {
    bool middle = c == 1 || c == 2;
    bool bothMiddle = cfg.enabled[1] && cfg.enabled[2] && cfg.enabled[3];
    mis.samples[c] =
        cfg.enabled[c] || c == 0 ? (middle && bothMiddle ? rounds / 2.0 : double(rounds)) : 0.0;
    mis.previousNorm[c] = toy::kNorm[c];
  }
  return mis;
}

// b from the pooled accumulators: b_{e_i} = b_{e_{i−1}} accum / samples (seed Alg. 4).
std::array<double, kChainCount> normalizations(const std::vector<int>& enabled,
                                               const ReplicaCounters& k) {
  std::array<double, kChainCount> b{1.0, 0.0, 0.0, 0.0};
  for (size_t i = 1; i < enabled.size(); ++i) {
    const ChainCounters& n = k.chain[enabled[i]];
    b[enabled[i]] = n.normSamples ? b[enabled[i - 1]] * n.normAccum / n.normSamples : 0.0;
  }
  return b;
}

// One light pass as the integrator runs it (photon_integrator.cpp, runLightPass): beginPass,
// advance to growing cumulative budgets (its chunks; here up to four pieces), finishPass.
// Returns the pass's rounds.
uint64_t runPass(ReplicaSet<Evaluator>& set, Evaluator& e, uint64_t paths,
                 const ChainMisContext& mis, const ChainMisContext& densityMis,
                 ReplicaCounters* counters) {
  set.beginPass(mis, densityMis, counters);
  const uint64_t piece = std::max<uint64_t>(1, paths / 4);
  for (uint64_t budget = std::min(paths, piece);; budget = std::min(paths, budget + piece)) {
    set.advance(e, budget);
    if (budget == paths) break;
  }
  set.finishPass(e);
  return set.passRounds();
}

// `paths`: the pass's budget of traced paths, as the integrator's M.
RunResult runOnce(const ChainConfig& cfg, uint64_t seed, uint64_t paths,
                  MisHeuristic h = MisHeuristic::Power) {
  const uint64_t rounds = paths;  // the MIS weights' planned N_c: any positive values are unbiased
  Evaluator e;
  ReplicaSet<Evaluator> set(cfg, seed);
  std::array<double, kChainCount> sumT{};
  set.seed(e, 1000, &sumT);
  ChainMisContext mis = misFor(cfg, rounds, h);
  RunResult r;
  r.rounds = runPass(set, e, paths, mis, densityMisFor(mis), &r.counters);
  r.traced = set.tracedPaths();
  r.b = normalizations(set.enabledChains(), r.counters);
  for (int c : set.enabledChains()) {
    const double n = static_cast<double>(r.counters.chain[c].samples);
    if (n > 0 && r.b[c] > 0) r.estimate += r.b[c] / n * e.phi[c];
    if (n > 0 && r.b[c] > 0 && c < 3) r.density += r.b[c] / n * e.psi[c];
  }
  return r;
}

struct Spread {
  double mean = 0, stdErr = 0;
};
template <class F>
Spread overRuns(int runs, F f) {
  double s = 0, s2 = 0;
  for (int i = 0; i < runs; ++i) {
    double v = f(i);
    s += v, s2 += v * v;
  }
  Spread out;
  out.mean = s / runs;
  out.stdErr = std::sqrt(std::max(0.0, (s2 / runs - out.mean * out.mean) / (runs - 1)));
  return out;
}

TEST(ReplicaSet, NormalizationsConvergeToTheirIntegrals) {
  ChainConfig cfg;
  const int runs = 24;
  std::array<Spread, kChainCount> b;
  for (int c = 1; c < kChainCount; ++c)
    b[c] = overRuns(runs, [&](int i) { return runOnce(cfg, 1000 + i, 20000).b[c]; });
  for (int c = 1; c < kChainCount; ++c)
    EXPECT_NEAR(b[c].mean, toy::kNorm[c], 4 * b[c].stdErr)
        << "chain " << c << " stdErr " << b[c].stdErr;
}

// Histogram of each chain's state over u0 (5 bins across R) against T_c/b_c's marginal, by a
// chi-square over the pooled states of independent runs (thinned: one state per run per 50
// rounds, past the toy chains' correlation length). With `frozen` the mutations are as small as
// allowed (d = 1e-4), so states move almost only by replica exchange: the product distribution
// ∏ T_c/b_c must survive the exchanges alone.
void expectStatesFollowTargets(bool frozen) {
  ChainConfig cfg;
  if (frozen) cfg.minSize = cfg.maxSize = cfg.initialSize = 1e-4f;
  constexpr int kBins = 5;
  std::array<std::array<double, kBins>, kChainCount> counts{};
  int total = 0;
  for (int run = 0; run < 40; ++run) {
    Evaluator e;
    ReplicaSet<Evaluator> set(cfg, 77 + run + (frozen ? 1000 : 0));
    set.seed(e, 2000, nullptr);  // seeds ∝ T_c: the chains start (nearly) in distribution
    ChainMisContext mis = misFor(cfg, 1, MisHeuristic::Power);
    ReplicaCounters k;
    for (int t = 0; t < 2000; ++t) {
      runPass(set, e, 1, mis, densityMisFor(mis), &k);
      if (t % 50 != 49) continue;
      ++total;
      for (int c = 1; c < kChainCount; ++c) {
        double u0 = set.stateRecord(c).u0;
        int bin = std::min(kBins - 1, static_cast<int>((u0 - 0.2) / 0.5 * kBins));
        ASSERT_TRUE(toy::inR(u0));
        counts[c][bin] += 1;
      }
    }
  }
  // Marginal of T_c over u0 ∝ 1 (c=1,2: S depends on u1 only) or ∝ 1 + 9u0² (c=3).
  for (int c = 1; c < kChainCount; ++c) {
    double chi2 = 0;
    double mass[kBins], sum = 0;
    for (int i = 0; i < kBins; ++i) {
      double a = 0.2 + 0.1 * i, bb = a + 0.1;
      mass[i] = c == 3 ? (bb - a) + 3 * (bb * bb * bb - a * a * a) : (bb - a);
      sum += mass[i];
    }
    for (int i = 0; i < kBins; ++i) {
      double expected = total * mass[i] / sum;
      chi2 += (counts[c][i] - expected) * (counts[c][i] - expected) / expected;
    }
    // 4 degrees of freedom: P(χ² > 23.5) = 1e-4.
    EXPECT_LT(chi2, 23.5) << "chain " << c << (frozen ? " (exchanges only)" : "");
  }
}

TEST(ReplicaSet, ChainStatesFollowTheirTargets) {
  expectStatesFollowTargets(false);
}
TEST(ReplicaSet, ExchangesAlonePreserveTheProductDistribution) {
  expectStatesFollowTargets(true);
}

TEST(ReplicaSet, EstimateIsUnbiasedForEveryMethodAndSplatting) {
  struct Case {
    const char* name;
    std::array<bool, 4> enabled;
    MisHeuristic mis;
    bool lazy;
  };
  const Case cases[] = {
      {"sppm", {true, false, false, false}, MisHeuristic::Power, false},
      {"rapt", {true, true, false, false}, MisHeuristic::Power, false},
      {"rapt-lazy", {true, true, false, false}, MisHeuristic::Power, true},
      {"fourchain", {true, true, true, true}, MisHeuristic::Power, false},
      {"fourchain-lazy", {true, true, true, true}, MisHeuristic::Power, true},
      {"fourchain-balance", {true, true, true, true}, MisHeuristic::Balance, false},
      {"fourchain-nomis", {true, true, true, true}, MisHeuristic::Off, false},
      {"l0l3", {true, false, false, true}, MisHeuristic::Power, false},
      {"l0l1l3", {true, true, false, true}, MisHeuristic::Power, false},
  };
  for (const Case& k : cases) {
    ChainConfig cfg;
    cfg.enabled = k.enabled;
    cfg.lazySplat = k.lazy;
    Spread s = overRuns(24, [&](int i) { return runOnce(cfg, 5000 + i, 4000, k.mis).estimate; });
    EXPECT_NEAR(s.mean, toy::kIntegralF, 4 * s.stdErr + 1e-12) << k.name << " stdErr " << s.stdErr;
    EXPECT_GT(s.stdErr, 0.0) << k.name;
  }
}

// Ψ, the deposits behind D_uni, must estimate the uniform density whichever chains run: its
// own MIS over L0–L2 is a partition of unity among the chains that feed it. With the image's
// four-chain weights it would estimate ∫(1 − w_3)·V, well below ∫V = 0.5 here.
// Tolerance: 4 standard errors of the mean over independent runs (as above).
TEST(ReplicaSet, DensityEstimateIsUnbiasedWhicheverChainsRun) {
  const std::array<bool, 4> sets[] = {{true, true, true, true},
                                      {true, true, false, true},
                                      {true, false, false, true},
                                      {true, true, true, false}};
  for (const auto& enabled : sets)
    for (MisHeuristic h : {MisHeuristic::Power, MisHeuristic::Balance}) {
      ChainConfig cfg;
      cfg.enabled = enabled;
      Spread s = overRuns(24, [&](int i) { return runOnce(cfg, 7000 + i, 4000, h).density; });
      EXPECT_NEAR(s.mean, toy::kNorm[1], 4 * s.stdErr + 1e-12)
          << enabled[1] << enabled[2] << enabled[3] << " heuristic " << int(h) << " stdErr "
          << s.stdErr;
      EXPECT_GT(s.stdErr, 0.0);
    }
}

TEST(ReplicaSet, EagerAndLazySplattingAgree) {
  ChainConfig eager, lazy;
  eager.lazySplat = false;
  lazy.lazySplat = true;
  Spread a = overRuns(30, [&](int i) { return runOnce(eager, 900 + i, 4000).estimate; });
  Spread b = overRuns(30, [&](int i) { return runOnce(lazy, 900 + i, 4000).estimate; });
  EXPECT_NEAR(a.mean, b.mean, 4 * std::hypot(a.stdErr, b.stdErr));
}

TEST(ReplicaSet, AdaptiveSizeDrivesAcceptanceToTheTarget) {
  // On the toy L3 even the largest step (d = 0.5) is accepted 54% of the time, so targets above
  // that are reachable and must be met, and a lower target must drive d to its upper bound.
  // The 0.02 tolerance covers the Robbins–Monro transient (gain 1/n) over 2e5 steps.
  for (float target : {0.6f, 0.75f}) {
    ChainConfig cfg;
    cfg.targetAcceptance = target;
    RunResult r = runOnce(cfg, 3, 200000);
    const ChainCounters& k = r.counters.chain[3];
    EXPECT_NEAR(static_cast<double>(k.accepts) / k.proposals, target, 0.02) << target;
  }
  ChainConfig cfg;
  cfg.targetAcceptance = 0.234f;
  Evaluator e;
  ReplicaSet<Evaluator> set(cfg, 4);
  set.seed(e, 1000, nullptr);
  ReplicaCounters k;
  const ChainMisContext mis = misFor(cfg, 20000, MisHeuristic::Power);
  runPass(set, e, 20000, mis, densityMisFor(mis), &k);
  EXPECT_FLOAT_EQ(set.adaptiveSize(3).size, cfg.maxSize);
}

TEST(ReplicaSet, ExchangeCountersAreConsistent) {
  ChainConfig cfg;
  RunResult r = runOnce(cfg, 11, 10000);
  for (int c = 0; c < 3; ++c) {
    EXPECT_LE(r.counters.exchange[c].accepts, r.counters.exchange[c].attempts);
    EXPECT_GT(r.counters.exchange[c].accepts, 0u) << c;
  }
  // One sample per chain per round (L1 and L2 alternate), and the path budget is met.
  EXPECT_EQ(r.counters.chain[0].samples, r.rounds);
  EXPECT_EQ(r.counters.chain[1].samples + r.counters.chain[2].samples, r.rounds);
  EXPECT_EQ(r.counters.chain[3].samples, r.rounds);
  EXPECT_GE(r.traced, 10000u);
  EXPECT_LT(r.traced, 10000u + 3);
}

// RAPT's schedule: a round whose uniform path is visible (probability b_1 = 0.5 in the toy)
// traces no mutation, so a rapt round costs 1.5 paths on average instead of 2. Over 20000
// paths (~13300 rounds) the binomial standard deviation of the visible count is ~58, so
// [1.45, 1.55] paths per round is a > 10σ band; off, exactly 2.
TEST(ReplicaSet, RaptScheduleReplacesTheMutationAfterAVisibleUniformPath) {
  ChainConfig cfg;
  cfg.enabled = {true, true, false, false};
  RunResult on = runOnce(cfg, 21, 20000);
  const double perRound = double(on.traced) / double(on.rounds);
  EXPECT_GT(perRound, 1.45);
  EXPECT_LT(perRound, 1.55);
  EXPECT_EQ(on.counters.chain[1].samples, on.rounds);
  cfg.uniformReplacesMutation = false;
  RunResult off = runOnce(cfg, 21, 20000);
  EXPECT_EQ(off.traced, 2 * off.rounds);
}

TEST(ChainMis, WeightsSumToOne) {
  Rng rng(5);
  for (MisHeuristic h : {MisHeuristic::Power, MisHeuristic::Balance, MisHeuristic::Off}) {
    for (int i = 0; i < 1000; ++i) {
      ChainMisContext ctx;
      ctx.heuristic = h;
      TargetValues t;
      for (int c = 0; c < kChainCount; ++c) {
        ctx.samples[c] = 1 + 100 * rng.uniform();
        ctx.previousNorm[c] = 0.01 + rng.uniform();
        t.t[c] = c == 0 ? 1.0 : 0.001 + 10 * rng.uniform();
      }
      double sum = 0;
      for (int c = 0; c < kChainCount; ++c) {
        double w = chainMisWeight(ctx, t, c);
        EXPECT_GE(w, 0.0);
        EXPECT_LE(w, 1.0);
        sum += w;
      }
      EXPECT_NEAR(sum, 1.0, 1e-12);
    }
  }
}

}  // namespace
}  // namespace quartet
