#pragma once
// The default bound on scattering events per path, shared by every estimator so that they
// converge to the same image. Russian roulette ends paths (the seed paper's code has no depth
// limit at all); the bound only stops a path trapped between delta surfaces (total internal
// reflection keeps a dielectric's throughput near 1). A bound of 16 biased a two-room scene
// with deep indirect transport by −2.8%; at 100 the light left in deeper paths of
// a closed room of albedo 0.8 is 0.8^100 ≈ 2e-10 of the total.
namespace quartet {

inline constexpr int kDefaultMaxDepth = 100;
// The largest bound a session accepts (render_session.cpp validates it).
inline constexpr int kMaxDepthLimit = 1024;

}  // namespace quartet
