#pragma once
// An allocator for the large per-pixel arrays that parallel passes fill, with two jobs:
//  - Default-insertion (std::vector::resize(n), vector(n)) leaves the new elements' bytes as the
//    page allocator gave them. A value-initialising resize writes every element on the calling
//    thread, so a fresh array was first touched, page fault by page fault, on one core: the first
//    camera pass at 512² (~30 MB of measurement points) scaled 1.45x on two threads, the later
//    ones 1.9x (issue 11). Sized this way, the pass's workers take those faults in parallel, each
//    on the records it writes. Construction with arguments (assign, resize(n, value),
//    push_back) is the usual one.
//  - Arrays of at least kLargePageThreshold bytes are aligned to 2 MiB and offered to the kernel
//    for transparent huge pages (madvise; Debian's THP setting is "madvise"). A 4 KiB page
//    fault cost ~9.5 µs on the project's 2-core VM (a 256 MiB first touch: 0.61 s on one thread,
//    0.39 s on two), a huge page ~0.2 µs per 4 KiB, and the render's faults dropped from
//    11.6k to 7.4k at 512² (fourchain, one iteration). The cost: each array's last huge page
//    partly used (fourchain's peak RSS +3 B per pixel at 1024², +6 at 2048², measured).
//
// Only for implicit-lifetime element types (aggregates or trivially default-constructible, and
// trivially destructible): storage from operator new already holds such objects, with
// indeterminate values until assigned, so skipping the construction starts no lifetime late.
#include <cstddef>
#include <memory>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace quartet {

template <class T>
struct OverwriteAllocator {
  static_assert(std::is_trivially_destructible_v<T> &&
                    (std::is_aggregate_v<T> || std::is_trivially_default_constructible_v<T>),
                "OverwriteAllocator: an implicit-lifetime element type");
  using value_type = T;

  static constexpr std::size_t kLargePage = std::size_t(2) << 20;
  static constexpr std::size_t kLargePageThreshold = kLargePage;

  OverwriteAllocator() = default;
  template <class U>
  OverwriteAllocator(const OverwriteAllocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    if (n > std::size_t(-1) / sizeof(T)) throw std::bad_array_new_length();
    if (!large(n)) return std::allocator<T>().allocate(n);
    const std::size_t bytes = (n * sizeof(T) + kLargePage - 1) / kLargePage * kLargePage;
    void* p = ::operator new(bytes, std::align_val_t(kLargePage));
#if defined(__linux__)
    madvise(p, bytes, MADV_HUGEPAGE);  // advice only: without THP the pages stay 4 KiB
#endif
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t n) noexcept {
    if (large(n))
      ::operator delete(p, std::align_val_t(kLargePage));
    else
      std::allocator<T>().deallocate(p, n);
  }

  template <class U>
  void construct(U*) noexcept {}  // default-insertion: the pass that owns the array writes it
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }

  template <class U>
  bool operator==(const OverwriteAllocator<U>&) const noexcept {
    return true;
  }

 private:
  static bool large(std::size_t n) {
    return n * sizeof(T) >= kLargePageThreshold;
  }
};

// A vector whose resize(n) leaves the new elements for a parallel pass to write.
template <class T>
using OverwriteVector = std::vector<T, OverwriteAllocator<T>>;

}  // namespace quartet
