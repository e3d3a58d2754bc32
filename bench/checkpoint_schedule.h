#pragma once
// When an equal-time benchmark run looks at its image: K times spaced evenly in log time between
// a first checkpoint t_1 and the budget T, t_k = t_1 (T / t_1)^{(k-1)/(K-1)}, so that error
// curves are sampled evenly on the log–log plots the report draws.
#include <cstddef>
#include <vector>

namespace quartet {

// Throws std::invalid_argument (one line) unless 0 < first <= budget, both finite, count >= 1.
// count == 1 gives {budget}; otherwise the first and last entries are exactly first and budget.
std::vector<double> logSpacedCheckpoints(double first, double budget, int count);

// The default first checkpoint: budget / 2^(count-1), i.e. checkpoints that double in time.
double doublingFirstCheckpoint(double budget, int count);

// How many checkpoints of the ascending schedule are due at `seconds` of rendering: a run
// records its image at the first iteration boundary at or after each t_k.
std::size_t checkpointsDue(const std::vector<double>& schedule, double seconds);

}  // namespace quartet
