#pragma once
// PCG32 (O'Neill 2014): 64-bit state, 2^63 selectable streams. Every pixel, sample and light
// path gets its own stream from a hash of (seed, purpose, indices), so images are identical for
// a seed whatever the thread count, and a long render never reuses a stream.
#include <cstdint>

namespace quartet {

// SplitMix64 finaliser: a bijective mixer used to derive stream ids from indices.
inline constexpr uint64_t mix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}
inline constexpr uint64_t hashIndices(uint64_t a, uint64_t b, uint64_t c = 0, uint64_t d = 0) {
  return mix64(a ^ mix64(b ^ mix64(c ^ mix64(d))));
}

class Rng {
 public:
  Rng() : Rng(0, 0) {}
  explicit Rng(uint64_t stream, uint64_t seed = 0x853c49e6748fea9bull) { reset(stream, seed); }

  void reset(uint64_t stream, uint64_t seed = 0x853c49e6748fea9bull) {
    state_ = 0;
    inc_ = (stream << 1u) | 1u;
    nextU32();
    state_ += seed;
    nextU32();
  }

  uint32_t nextU32() {
    uint64_t old = state_;
    state_ = old * 6364136223846793005ull + inc_;
    uint32_t xorshifted = static_cast<uint32_t>(((old >> 18u) ^ old) >> 27u);
    uint32_t rot = static_cast<uint32_t>(old >> 59u);
    return (xorshifted >> rot) | (xorshifted << ((~rot + 1u) & 31));
  }

  // Uniform in [0, 1): 24 random mantissa bits, so the result is never rounded up to 1.
  float uniform() { return static_cast<float>(nextU32() >> 8) * 0x1p-24f; }
  double uniformDouble() {
    uint64_t hi = nextU32(), lo = nextU32();
    return static_cast<double>(((hi << 32) | lo) >> 11) * 0x1p-53;
  }

 private:
  uint64_t state_ = 0;
  uint64_t inc_ = 1;
};

}  // namespace quartet
