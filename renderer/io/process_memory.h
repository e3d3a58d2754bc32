#pragma once
// How much memory this process can ever have, for refusing work that cannot fit before it is
// allocated (a scene's geometry, a render's image state): one clear line instead of
// std::bad_alloc or the kernel's OOM killer part way through.
#include <string>

namespace quartet {

// The least of physical memory, this process's address-space and data limits (setrlimit) and
// its cgroup's memory.max: more than this can never be allocated here.
double usableMemoryBytes();

// "2.4 GB", "270 GB": sizes in the refusal messages.
std::string gigabytes(double bytes);

}  // namespace quartet
