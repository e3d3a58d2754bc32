#include "scene/load_progress.h"

namespace quartet {

void LoadProgress::at(const char* phase, double fraction) const {
  if (report) report(phase, fraction);
  if (cancelled()) throw LoadCancelled();
}

}  // namespace quartet
