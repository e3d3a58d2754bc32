#pragma once
// The four chains' target values of one light sub-path (seed Table II): T_0 = 1, T_1 = V,
// T_2 = V·S, T_3 = V·S·D. All four are evaluated in one pass over the path's hit set, because
// exchanges and MIS need the cross values (method.md §3.1).
#include <array>

namespace quartet {

inline constexpr int kChainCount = 4;

struct TargetValues {
  std::array<double, kChainCount> t{1.0, 0.0, 0.0, 0.0};
  bool visible() const { return t[1] > 0.0; }
};

}  // namespace quartet
