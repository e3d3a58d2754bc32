#pragma once
// The photon methods' settings as command-line options, declared once for every executable
// that renders (quartet, quartet-render), so names, help and checks cannot drift apart.
#include <CLI/CLI.hpp>

#include <string>

#include "integrator/photon_integrator.h"

namespace quartet {

// Options whose command-line form is a word, turned into settings by applyPhotonWords.
struct PhotonWords {
  std::string direct = "nee";
  std::string mis;  // "" = the method's default
};

inline void addPhotonOptions(CLI::App& app, PhotonSettings& p, PhotonWords& words) {
  app.add_option("--photons", p.photonsPerIteration,
                 "M: light paths (rounds of seed Alg. 1) per iteration")
      ->capture_default_str();
  app.add_option("--alpha", p.alpha, "SPPM radius reduction alpha in (0,1)")->capture_default_str();
  app.add_option(
         "--radius-scale", p.radiusScale,
         "initial radius = scale x pixel footprint (0: chosen by a uniform probe so the median "
         "point expects --photons-per-point photons per iteration)")
      ->capture_default_str();
  app.add_option(
         "--photons-per-point", p.photonsPerPoint,
         "automatic initial radius: expected uniform photons per iteration at the median point")
      ->capture_default_str();
  app.add_option("--direct", words.direct,
                 "direct light at measurement points: nee (next-event estimation) or photons")
      ->capture_default_str();
  app.add_option(
         "--direct-samples", p.directSamples,
         "NEE light samples per point per iteration (0: about a tenth of the light pass's rays)")
      ->capture_default_str();
  app.add_option("--target-acceptance", p.targetAcceptance, "adaptive mutation target acceptance")
      ->capture_default_str();
  app.add_option("--mutation-min", p.minMutation, "smallest mutation size")->capture_default_str();
  app.add_option("--mutation-max", p.maxMutation, "largest mutation size")->capture_default_str();
  app.add_option("--mutation-initial", p.initialMutation, "initial mutation size")
      ->capture_default_str();
  app.add_option("--mis", words.mis,
                 "chain MIS heuristic: power or balance (default: the method's)");
  app.add_flag("--lazy-splat,!--eager-splat", p.lazySplat,
               "splat a state's expected-value weights once, when it leaves (the default: the "
               "same sums as --eager-splat's two splats per update, seed Alg. 2, up to rounding)");
  app.add_option("--burn-in", p.burnIn,
                 "per chain per iteration: updates that neither splat nor count")
      ->capture_default_str();
  app.add_option("--eps-s", p.epsilonS, "floor epsilon_S of the inverse kernel size")
      ->capture_default_str();
  app.add_option("--eps-d", p.epsilonD, "floor epsilon_D of the inverse density")
      ->capture_default_str();
  app.add_option("--seed-candidates", p.seedCandidates, "uniform candidates for seeding the chains")
      ->capture_default_str();
  app.add_option("--exchange-interval", p.exchangeInterval,
                 "replica exchanges every N rounds (seed Alg. 1: 1)")
      ->capture_default_str();
}

// Returns a one-line problem, or "" after storing the words' meaning in p.
inline std::string applyPhotonWords(const PhotonWords& words, PhotonSettings& p) {
  if (words.direct != "nee" && words.direct != "photons")
    return "unknown --direct '" + words.direct + "' (nee, photons)";
  p.direct = words.direct == "nee" ? DirectLight::NextEvent : DirectLight::Photons;
  if (words.mis == "power")
    p.mis = MisHeuristic::Power;
  else if (words.mis == "balance")
    p.mis = MisHeuristic::Balance;
  else if (!words.mis.empty())
    return "unknown --mis '" + words.mis + "' (power, balance)";
  return {};
}

}  // namespace quartet
