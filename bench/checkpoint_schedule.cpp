#include "bench/checkpoint_schedule.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace quartet {

std::vector<double> logSpacedCheckpoints(double first, double budget, int count) {
  if (count < 1) throw std::invalid_argument("checkpoints: the count must be at least 1");
  if (!std::isfinite(budget) || budget <= 0.0)
    throw std::invalid_argument(
        "checkpoints: the time budget must be a positive number of seconds");
  if (count == 1) return {budget};
  if (!std::isfinite(first) || first <= 0.0 || first > budget)
    throw std::invalid_argument("checkpoints: the first checkpoint must be in (0, budget]");
  std::vector<double> times(static_cast<std::size_t>(count));
  const double ratio = budget / first;
  for (int k = 0; k < count; ++k)
    times[static_cast<std::size_t>(k)] = first * std::pow(ratio, double(k) / double(count - 1));
  // pow rounds; the ends are the user's numbers exactly, and rounding must not break monotonicity.
  times.front() = first;
  times.back() = budget;
  for (std::size_t k = 1; k < times.size(); ++k) times[k] = std::max(times[k], times[k - 1]);
  return times;
}

double doublingFirstCheckpoint(double budget, int count) {
  return count <= 1 ? budget : budget / std::exp2(double(count - 1));
}

std::size_t checkpointsDue(const std::vector<double>& schedule, double seconds) {
  return static_cast<std::size_t>(std::upper_bound(schedule.begin(), schedule.end(), seconds) -
                                  schedule.begin());
}

}  // namespace quartet
