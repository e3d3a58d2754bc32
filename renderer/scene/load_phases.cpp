#include <cstdio>

#include "scene/scene.h"

namespace quartet {

std::string describeLoadPhases(const std::vector<LoadPhaseTime>& phases) {
  std::string out;
  for (const LoadPhaseTime& p : phases) {
    char item[96];
    std::snprintf(item, sizeof item, "%s%s %.2f s", out.empty() ? "" : ", ", p.name.c_str(),
                  p.seconds);
    out += item;
  }
  return out;
}

}  // namespace quartet
