#pragma once
// Every method a render can run, under the name --method takes: the reference path tracer and
// the photon methods of photon_methods.h, in the order the CLI help and the viewer list them.
// makeIntegrator (progressive_integrator.h) builds the integrator of any of them.
#include <array>
#include <cstddef>
#include <string_view>

#include "integrator/photon_methods.h"

namespace quartet {

struct RenderMethod {
  std::string_view name;
  const PhotonMethod* photon = nullptr;  // the photon method's table entry; null: the path tracer
  std::string_view description;

  constexpr bool pathTracer() const { return photon == nullptr; }
};

inline constexpr std::array<RenderMethod, 1 + std::size(kPhotonMethods)> kRenderMethods = [] {
  std::array<RenderMethod, 1 + std::size(kPhotonMethods)> methods{};
  methods[0] = {"pt", nullptr, "reference path tracer: NEE + BSDF sampling, Russian roulette"};
  for (std::size_t i = 0; i < std::size(kPhotonMethods); ++i)
    methods[i + 1] = {kPhotonMethods[i].name, &kPhotonMethods[i], kPhotonMethods[i].description};
  return methods;
}();

inline constexpr const RenderMethod* findRenderMethod(std::string_view name) {
  for (const RenderMethod& m : kRenderMethods)
    if (m.name == name) return &m;
  return nullptr;
}

}  // namespace quartet
