#pragma once
// The memory a render will need, estimated before anything is allocated, against the memory this
// process can have: an impossible image size is refused in one line up front instead of ending
// in std::bad_alloc or the kernel's OOM killer part way through.
#include <string>

#include "io/process_memory.h"  // usableMemoryBytes, which the check compares with

namespace quartet {

struct RenderFootprint {
  bool pathTracer = false;
  int width = 0, height = 0;
  int threads = 0;       // 0 = all cores, as the integrators read it
  bool session = false;  // a RenderSession (viewer): published frames on top of the integrator
};

// Peak resident bytes, estimated from above (the .cpp says where the constants come from).
double estimatePeakBytes(const RenderFootprint& f);

// Empty when the estimate fits in usableMemoryBytes(), else one line for the user, e.g.
// "image 16384x16384 (fourchain, 2 threads) needs about 270 GB of memory, more than the 24 GB
// this process can use; lower --width/--height or --threads".
std::string checkRenderMemory(const RenderFootprint& f, const std::string& method);

}  // namespace quartet
