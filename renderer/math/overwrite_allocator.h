#pragma once
// An allocator for the large per-pixel arrays that parallel passes fill, with two jobs:
//  - Default-insertion (std::vector::resize(n), vector(n)) leaves the new elements' bytes as the
//    page allocator gave them. A value-initialising resize writes every element on the calling
//    thread, so a fresh array was first touched, page fault by page fault, on one core: the first
//    camera pass at 512² (~30 MB of measurement points) scaled 1.45x on two threads, the later
//    ones 1.9x. Sized this way, the pass's workers take those faults in parallel, each
//    on the records it writes. Construction with arguments (assign, resize(n, value),
//    push_back) is the usual one.
//  - Arrays of at least kLargePageThreshold bytes are mapped on their own, 2 MiB-aligned, and
//    offered to the kernel for transparent huge pages (madvise; THP is in "madvise" mode on the
//    project's machines). A 4 KiB page fault cost ~9.5 µs on the project's 2-core VM (a 256 MiB
//    first touch: 0.61 s on one thread, 0.39 s on two), a huge page ~0.2 µs per 4 KiB, and the
//    render's faults dropped from 11.6k to 7.4k at 512² (fourchain, one iteration). Mapped
//    directly rather than through malloc, they go back to the system when freed and the advice
//    stays off the heap that other allocations reuse. The cost: each array's last huge page is
//    partly used.
// Not covered: std::vector<bool> (its own storage, zero-filled) and emplace_back() without
// arguments (which, like resize, leaves the element unwritten).
//
// Only for implicit-lifetime element types (aggregates or trivially default-constructible, and
// trivially destructible), whose bytes hold no invariant a constructor would set up; every
// array of this kind is written in full by its owner before anything reads it.
#include <cstddef>
#include <cstdint>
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
    if (n > (std::size_t(-1) - 2 * kLargePage) / sizeof(T)) throw std::bad_array_new_length();
    if (!large(n)) return std::allocator<T>().allocate(n);
#if defined(__linux__)
    // Over-map by one large page, then trim both ends to a 2 MiB-aligned run of whole pages.
    const std::size_t bytes = mappedBytes(n);
    void* map = mmap(nullptr, bytes + kLargePage, PROT_READ | PROT_WRITE,
                     MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (map == MAP_FAILED) throw std::bad_alloc();
    const auto base = reinterpret_cast<std::uintptr_t>(map);
    const std::uintptr_t aligned = (base + kLargePage - 1) & ~std::uintptr_t(kLargePage - 1);
    if (aligned > base) munmap(map, aligned - base);
    const std::uintptr_t end = aligned + bytes, mapEnd = base + bytes + kLargePage;
    if (mapEnd > end) munmap(reinterpret_cast<void*>(end), mapEnd - end);
    madvise(reinterpret_cast<void*>(aligned), bytes, MADV_HUGEPAGE);  // advice: may stay 4 KiB
    return reinterpret_cast<T*>(aligned);
#else
    return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t(kLargePage)));
#endif
  }
  void deallocate(T* p, std::size_t n) noexcept {
    if (!large(n)) {
      std::allocator<T>().deallocate(p, n);
      return;
    }
#if defined(__linux__)
    munmap(static_cast<void*>(p), mappedBytes(n));
#else
    ::operator delete(static_cast<void*>(p), std::align_val_t(kLargePage));
#endif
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
  static std::size_t mappedBytes(std::size_t n) {
    return (n * sizeof(T) + kLargePage - 1) / kLargePage * kLargePage;
  }
};

// A vector whose resize(n) leaves the new elements for a parallel pass to write.
template <class T>
using OverwriteVector = std::vector<T, OverwriteAllocator<T>>;

// Frees v's storage (v = {} would keep it: that is assign from an empty initializer list).
template <class V>
void releaseStorage(V& v) {
  V().swap(v);
}

}  // namespace quartet
