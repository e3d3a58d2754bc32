#pragma once
// One set of replica-exchange chains (seed Algorithms 1–4) over any path evaluator. Several
// sets run side by side, one per thread; their counters and normalization sums are pooled at
// the end of an iteration.
//
// Evaluator requirements (static dispatch, no virtual calls in the hot loop):
//   using Record = ...;                        // what a state must keep to be splatted again
//   TargetValues evaluate(PrimarySample& u, Rng& rng, Record* out);   // traces X(u) once
//   void splat(const Record& r, int chain, double weight, double densityWeight);
//                                        // Φ_c += weight · F(X), Ψ_c += densityWeight · deposits
// `weight` already holds the expected-value weight, the chain MIS weight over every splatting
// chain and 1/T_c(X) (seed Alg. 5 line 11). `densityWeight` is the same with the MIS weight
// taken over the chains that feed the density estimate D_uni only (method.md §3.1: Ψ has its
// own MIS over L0–L2, L3's weight 0); it is 0 for chains that do not feed it. With the image's
// weights instead, Ψ would estimate (1 − w_3)·density, lowest exactly where L3 already samples
// most: a feedback that drove b_3/b_2 from 1 to ~0.25 in 40 iterations.
//
// Chains may be switched off to build the other methods from the same parts (method.md §6):
// enabled = {0} is uniform SPPM, {0,1} RAPT, {0,1,2,3} the seed, {0,3} and {0,1,3} ablations.
// With enabled chains e_0 = 0 < e_1 < … < e_m, one round is seed Alg. 1 generalised: step e_0,
// accumulate b_{e_1}, exchange e_0 ↔ e_1; step one of the middle chains e_1..e_{m−1} in turn
// (the seed alternates L1 and L2), accumulate the next chain's b, exchange with it; step e_m.
#include <algorithm>
#include <array>
#include <atomic>
#include <utility>
#include <vector>

#include "math/vec.h"
#include "mcmc/adaptive_size.h"
#include "mcmc/chain_mis.h"
#include "mcmc/chain_stats.h"
#include "mcmc/primary_sample.h"
#include "mcmc/targets.h"
#include "metrics/cost_profile.h"

namespace quartet {

// Lazy splatting measured 11% off fourchain's light pass on glass-mirror-room (11.7 deposits per
// path), within ±2% on the shipped scenes.
inline constexpr bool kDefaultLazySplat = true;

struct ChainConfig {
  std::array<bool, kChainCount> enabled{true, true, true, true};
  float targetAcceptance = kDefaultTargetAcceptance;  // mcmc/adaptive_size.h
  float minSize = kDefaultMinMutation, maxSize = kDefaultMaxMutation,
        initialSize = kDefaultInitialMutation;
  // Accumulate a state's expected-value weight and splat it when the state leaves (method.md
  // §3.2's lazy form): one splat per update instead of two, the same sums up to rounding.
  // The default (kDefaultLazySplat, which PhotonSettings shares); false is seed Alg. 2 as
  // written.
  bool lazySplat = kDefaultLazySplat;
  int burnIn = 0;  // per chain per iteration: updates that neither splat nor count
  // Every proposal a fresh uniform u (mutation size ∞: v ± ξ mod 1 is uniform): turns each
  // chain into an independence sampler, the check that the machinery reduces to plain Monte
  // Carlo (style.md, after Mitsuba and pbrt-v4).
  bool independentProposals = false;
  // Exchange schedule: attempt the replica exchanges every `exchangeInterval` rounds (1: every
  // round, as seed Alg. 1 does). Normalization sums are kept every round either way.
  int exchangeInterval = 1;
  // RAPT's schedule (Hachisuka & Jensen 2011, as the seed paper's code runs it): in a round
  // whose fresh uniform path is visible and so becomes L1's state, L1 records that state as its
  // sample instead of also mutating it. L1's transition is then the mixture "with probability
  // b_1 an independent draw from its target, else a Metropolis step", which keeps V·uniform
  // invariant, and uniform exploration continues for as long as it finds visible paths.
  bool uniformReplacesMutation = true;
};

template <class Evaluator>
class ReplicaSet {
 public:
  using Record = typename Evaluator::Record;

  ReplicaSet(const ChainConfig& config, uint64_t stream) : config_(config), rng_(stream) {
    for (int c = 0; c < kChainCount; ++c) {
      if (config.enabled[c] || c == 0) enabled_.push_back(c);
      size_[c].size = config.initialSize;
      size_[c].target = config.targetAcceptance;
      size_[c].minSize = config.minSize;
      size_[c].maxSize = config.maxSize;
      states_[c].T.t = {1.0, 0.0, 0.0, 0.0};
    }
  }

  const std::vector<int>& enabledChains() const { return enabled_; }
  const AdaptiveSize& adaptiveSize(int c) const { return size_[c]; }
  AdaptiveSize& adaptiveSize(int c) { return size_[c]; }
  const TargetValues& stateTargets(int c) const { return states_[c].T; }
  const Record& stateRecord(int c) const { return states_[c].record; }
  Rng& rng() { return rng_; }

  // Proposal-tier edits (architecture.md): take effect from the next update, no reset.
  void setExchangeInterval(int interval) { config_.exchangeInterval = std::max(1, interval); }
  void setProposalSettings(float targetAcceptance, float minSize, float maxSize) {
    for (auto& s : size_) {
      s.target = targetAcceptance;
      s.minSize = minSize;
      s.maxSize = maxSize;
      s.size = std::clamp(s.size, minSize, maxSize);
    }
  }

  // Seeds every chain from `candidates` uniform paths, choosing chain c's state with
  // probability ∝ T_c by reservoir sampling (method.md §7.1). sumT[c] += Σ T_c over the
  // candidates, so sumT[c]/candidates estimates b_c. Chains without a candidate of T_c > 0 stay
  // unseeded (T_c = 0) and are retried by the next call. A seeding cut into pieces passes the
  // same reservoir to every piece (then the pieces choose exactly as one call would);
  // splatForPreview splats each candidate into chain 0's buffer with weight 1, for a viewer's
  // image of the uniform candidates (the caller clears that buffer before the light pass).
  struct SeedReservoir {
    std::array<double, kChainCount> weight{};
  };
  void seed(Evaluator& e, int candidates, std::array<double, kChainCount>* sumT,
            SeedReservoir* reservoir = nullptr, bool splatForPreview = false) {
    SeedReservoir local;
    std::array<double, kChainCount>& weight = (reservoir ? *reservoir : local).weight;
    State candidate;
    for (int k = 0; k < candidates; ++k) {
      candidate.u.resetUniform();
      candidate.T = e.evaluate(candidate.u, rng_, &candidate.record);
      if (splatForPreview) e.splat(candidate.record, 0, 1.0, 0.0);
      for (int c : enabled_) {
        if (c == 0 || !(candidate.T.t[c] > 0.0)) continue;
        weight[c] += candidate.T.t[c];
        if (rng_.uniformDouble() * weight[c] < candidate.T.t[c]) states_[c] = candidate;
      }
      if (sumT)
        for (int c = 0; c < kChainCount; ++c) (*sumT)[c] += candidate.T.t[c];
    }
  }

  bool seeded(int c) const { return states_[c].T.t[c] > 0.0; }

  // Re-evaluates every stored state against new measurement points (method.md §7.2). The
  // primary samples are kept; targets and records are replaced.
  void reevaluate(Evaluator& e) {
    for (int c : enabled_) {
      if (c == 0) continue;
      State& s = states_[c];
      if (s.u.size() == 0) continue;
      s.T = e.evaluate(s.u, rng_, &s.record);
      s.pendingWeight = 0.0;
    }
  }

  // One light pass: beginPass, advance to growing cumulative budgets, finishPass. Rounds of seed
  // Algorithm 1 until the pass has traced the last budget's light paths (at least one round),
  // with MIS context `mis` for the image and `densityMis` for the density estimate (its
  // samples[c] = 0 for chains that do not feed D_uni), counted into `counters`. The pieces let a
  // long pass stop for the viewer's running estimate or be cancelled, and make exactly the
  // rounds one advance to the last budget makes.
  void beginPass(const ChainMisContext& mis, const ChainMisContext& densityMis,
                 ReplicaCounters* counters) {
    mis_ = &mis;
    densityMis_ = &densityMis;
    counters_ = counters;
    updatesThisIteration_.fill(0);
    traced_ = 0;
    passRounds_ = 0;
  }
  // Rounds until this pass has traced `pathBudget` paths (the pass's first call makes at least
  // one). Returns early, between rounds, once *cancel is true (polled every kCancelPoll rounds:
  // an atomic load per round would be cheap too, but the poll keeps it off the profile).
  void advance(Evaluator& e, uint64_t pathBudget, const std::atomic<bool>* cancel = nullptr) {
    const int m = static_cast<int>(enabled_.size()) - 1;
    while (traced_ < pathBudget || passRounds_ == 0) {
      if (cancel && passRounds_ % kCancelPoll == 0 && cancel->load(std::memory_order_relaxed))
        return;
      ++passRounds_;
      markCost(CostComponent::ChainStep);
      const bool exchanges =
          ++round_ % static_cast<uint64_t>(std::max(1, config_.exchangeInterval)) == 0;
      stepUniform(e);  // seed Alg. 1 line 3
      if (m == 0) continue;
      accumulateNormalization(0, enabled_[1]);  // line 5
      const bool fromUniform = exchanges && exchange(e, 0, enabled_[1]) && enabled_[1] == 1 &&
                               config_.uniformReplacesMutation;  // line 7
      if (m >= 2) {                                              // lines 9–20
        const int c = enabled_[1 + middle_];
        middle_ = (middle_ + 1) % (m - 1);
        const int next = nextEnabled(c);
        if (c == 1 && fromUniform) {
          recordFreshState(e, c);
        } else {
          step(e, c);
        }
        accumulateNormalization(c, next);
        if (exchanges) exchange(e, c, next);
      }
      if (m == 1 && fromUniform) {
        recordFreshState(e, enabled_[m]);
      } else {
        step(e, enabled_[m]);  // line 22
      }
    }
  }
  void finishPass(Evaluator& e) { flushAll(e); }
  uint64_t passRounds() const { return passRounds_; }
  static constexpr uint64_t kCancelPoll = 64;

  uint64_t tracedPaths() const { return traced_; }

 private:
  struct State {
    PrimarySample u;
    Record record{};
    TargetValues T;
    double pendingWeight = 0.0;  // lazy splatting: expected-value weight not yet splatted
  };

  int nextEnabled(int c) const {
    auto it = std::find(enabled_.begin(), enabled_.end(), c);
    return *(it + 1);
  }

  bool countsThisUpdate(int c) { return ++updatesThisIteration_[c] > config_.burnIn; }

  void splat(Evaluator& e, int c, const State& s, double weight) {
    markCost(CostComponent::MisSplat);
    if (!(weight > 0.0) || !(s.T.t[c] > 0.0)) return;
    counters_->chain[c].splatWeight += weight;
    const double w = chainMisWeight(*mis_, s.T, c);
    counters_->chain[c].recordMisWeight(w);
    const double wd = densityMis_->samples[c] > 0.0 ? chainMisWeight(*densityMis_, s.T, c) : 0.0;
    if (w > 0.0 || wd > 0.0) {
      ++counters_->chain[c].splats;
      e.splat(s.record, c, weight * w / s.T.t[c], weight * wd / s.T.t[c]);
    }
  }

  void flush(Evaluator& e, int c) {
    State& s = states_[c];
    if (s.pendingWeight > 0.0) splat(e, c, s, s.pendingWeight);
    s.pendingWeight = 0.0;
  }
  void flushAll(Evaluator& e) {
    for (int c : enabled_) flush(e, c);
  }

  // L0: a fresh uniform u; T_0 = 1, so the proposal is always accepted and splatted whole
  // (method.md §5: L0 keeps no state).
  void stepUniform(Evaluator& e) {
    State& x = states_[0];
    x.u.resetUniform();
    x.T = e.evaluate(x.u, rng_, &x.record);
    ++traced_;
    ChainCounters& k = counters_->chain[0];
    ++k.proposals, ++k.accepts;
    if (!countsThisUpdate(0)) return;
    ++k.samples;
    splat(e, 0, x, 1.0);
  }

  // Metropolis–Hastings update of chain c (seed Alg. 2). Returns whether it produced a sample.
  bool step(Evaluator& e, int c) {
    markCost(CostComponent::ChainStep);
    State& x = states_[c];
    ChainCounters& k = counters_->chain[c];
    if (x.u.size() == 0 && !(x.T.t[c] > 0.0)) {
      ++k.staleSteps;  // never seeded: nothing to mutate yet (method.md §7.1)
      return false;
    }
    const bool stale = !(x.T.t[c] > 0.0);
    x.u.beginProposal(config_.independentProposals ? kInfinity : size_[c].size);
    const TargetValues ty = e.evaluate(x.u, rng_, &proposal_.record);
    markCost(CostComponent::ChainStep);
    ++traced_;
    proposal_.T = ty;
    if (stale) {
      // method.md §7.2: accept the first proposal with T_c > 0 unconditionally; a stale state
      // splats nothing and counts no sample.
      ++k.staleSteps;
      if (ty.t[c] > 0.0) {
        acceptProposal(c);
      } else {
        x.u.reject();
      }
      return false;
    }
    // a = min(1, T(Y)/T(X)), and a = 0 without any division when T(Y) = 0 (method.md §3.2).
    const double a = ty.t[c] > 0.0 ? std::min(1.0, ty.t[c] / x.T.t[c]) : 0.0;
    const bool counts = countsThisUpdate(c);
    const bool lazy = config_.lazySplat;
    if (counts) {
      ++k.samples;
      if (lazy) {
        x.pendingWeight += 1.0 - a;
      } else {
        splat(e, c, proposal_, a);
        splat(e, c, x, 1.0 - a);
        markCost(CostComponent::ChainStep);
      }
    }
    ++k.proposals;
    const bool accepted = a > 0.0 && rng_.uniformDouble() < a;
    if (accepted) {
      ++k.accepts;
      if (lazy) flush(e, c);  // X leaves with every weight it gathered
      markCost(CostComponent::ChainStep);
      acceptProposal(c);
      // Lazy: Y's own weight a travels with it as the new state's first pending weight, so
      // every update costs one splat (of whichever of X and Y leaves), not two.
      if (lazy && counts) x.pendingWeight = a;
    } else {
      if (lazy && counts) splat(e, c, proposal_, a);  // Y is dropped: its weight now
      markCost(CostComponent::ChainStep);
      x.u.reject();
    }
    if (!config_.independentProposals) size_[c].record(accepted);
    return counts;
  }

  // RAPT's schedule (ChainConfig::uniformReplacesMutation): chain c has just received a fresh
  // uniform state by exchange; it records that state as this update's sample, splatted whole.
  void recordFreshState(Evaluator& e, int c) {
    State& x = states_[c];
    ChainCounters& k = counters_->chain[c];
    if (!(x.T.t[c] > 0.0) || !countsThisUpdate(c)) return;
    ++k.samples;
    if (config_.lazySplat) {
      x.pendingWeight += 1.0;
    } else {
      splat(e, c, x, 1.0);
    }
  }

  void acceptProposal(int c) {
    State& x = states_[c];
    x.u.accept();
    std::swap(x.record, proposal_.record);
    x.T = proposal_.T;
    x.pendingWeight = 0.0;
  }

  // seed Alg. 4 line 3: accum_{next} += T_next(X_c) / T_c(X_c), for a valid state of chain c.
  // Burn-in suppresses splats only: the normalization keeps every valid update, so discarding
  // contributions cannot upset it (method.md §7.3).
  void accumulateNormalization(int c, int next) {
    markCost(CostComponent::Exchange);
    const State& x = states_[c];
    if (!(x.T.t[c] > 0.0)) return;
    ChainCounters& k = counters_->chain[next];
    k.normAccum += x.T.t[next] / x.T.t[c];
    ++k.normSamples;
  }

  // seed Alg. 3: swap states (with their primary samples) with probability
  // min(1, T_c(X_n) T_n(X_c) / (T_c(X_c) T_n(X_n))). A neighbour with no valid state yet
  // (unseeded or stale, T_n(X_n) = 0) is seeded with a copy of X_c when T_n(X_c) > 0 instead:
  // the ratio's denominator is 0 there, and swapping would leave chain c stale in turn.
  // Returns whether chain n received chain c's state.
  bool exchange(Evaluator& e, int c, int n) {
    markCost(CostComponent::Exchange);
    State& xc = states_[c];
    State& xn = states_[n];
    if (!(xn.T.t[n] > 0.0)) {
      if (xc.T.t[n] > 0.0) {
        xn = xc;
        xn.pendingWeight = 0.0;
        return true;
      }
      return false;
    }
    const double num = xn.T.t[c] * xc.T.t[n];
    const double den = xc.T.t[c] * xn.T.t[n];
    const double r = num > 0.0 && den > 0.0 ? std::min(1.0, num / den) : 0.0;
    ExchangeCounters& k = counters_->exchange[c];
    ++k.attempts;
    if (r > 0.0 && rng_.uniformDouble() < r) {
      ++k.accepts;
      if (config_.lazySplat) {
        flush(e, c);
        flush(e, n);
      }
      std::swap(xc, xn);
      return true;
    }
    return false;
  }

  ChainConfig config_;
  Rng rng_;
  std::vector<int> enabled_;
  std::array<State, kChainCount> states_{};
  State proposal_{};
  std::array<AdaptiveSize, kChainCount> size_{};
  std::array<int, kChainCount> updatesThisIteration_{};
  int middle_ = 0;
  uint64_t round_ = 0;
  uint64_t traced_ = 0;      // light paths evaluated by this pass
  uint64_t passRounds_ = 0;  // rounds of this pass
  const ChainMisContext* mis_ = nullptr;
  const ChainMisContext* densityMis_ = nullptr;
  ReplicaCounters* counters_ = nullptr;
};

}  // namespace quartet
