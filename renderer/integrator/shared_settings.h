#pragma once
// The settings that every method's camera side reads, declared once (session/setting_table.h) on
// PhotonSettings: image size, seed and scattering depth. The settings of a part that needs them
// (the path tracer's, the camera pass's) take them from here, so that the list is written once
// and a part cannot be handed one of them but not another.
#include "integrator/photon_integrator.h"

namespace quartet {

template <class Settings>
void copyImageSettings(const PhotonSettings& from, Settings& to) {
  to.width = from.width;
  to.height = from.height;
  to.seed = from.seed;
  to.maxDepth = from.maxDepth;
}

}  // namespace quartet
