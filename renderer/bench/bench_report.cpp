#include "bench/bench_report.h"

#include <cmath>
#include <cstdio>
#include <map>

namespace quartet {

std::optional<double> timeToReachError(const std::vector<double>& seconds,
                                       const std::vector<double>& errors, double target) {
  for (std::size_t k = 0; k < seconds.size() && k < errors.size(); ++k) {
    if (errors[k] > target) continue;
    if (k == 0) return seconds[0];
    const double e0 = errors[k - 1], e1 = errors[k], t0 = seconds[k - 1], t1 = seconds[k];
    if (e0 <= 0.0 || e1 <= 0.0 || t0 <= 0.0 || t1 <= 0.0 || e0 == e1) return t1;
    const double f = (std::log(target) - std::log(e0)) / (std::log(e1) - std::log(e0));
    return std::exp(std::log(t0) + f * (std::log(t1) - std::log(t0)));
  }
  return std::nullopt;
}

namespace {

// Per scene and method, the mean over seeds of each checkpoint: one averaged curve.
struct Curve {
  std::vector<double> seconds, relMse, rmse, mape;
  std::vector<int> runs;
};

std::string format(const char* pattern, double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, pattern, v);
  return buffer;
}

}  // namespace

std::string formatBenchReport(const std::vector<BenchRow>& rows, const std::string& baseline) {
  std::map<std::string, std::map<std::string, Curve>> curves;
  std::vector<std::string> sceneOrder, methodOrder;
  for (const BenchRow& r : rows) {
    if (!curves.count(r.scene)) sceneOrder.push_back(r.scene);
    bool known = false;
    for (const std::string& m : methodOrder) known = known || m == r.method;
    if (!known) methodOrder.push_back(r.method);
    Curve& c = curves[r.scene][r.method];
    const std::size_t k = static_cast<std::size_t>(r.checkpoint);
    if (c.seconds.size() <= k) {
      for (auto* v : {&c.seconds, &c.relMse, &c.rmse, &c.mape}) v->resize(k + 1, 0.0);
      c.runs.resize(k + 1, 0);
    }
    c.seconds[k] += r.seconds;
    c.relMse[k] += r.whole.relMse;
    c.rmse[k] += r.whole.rmse;
    c.mape[k] += r.whole.mape;
    ++c.runs[k];
  }
  for (auto& [scene, methods] : curves)
    for (auto& [method, c] : methods)
      for (std::size_t k = 0; k < c.runs.size(); ++k)
        if (c.runs[k] > 0)
          for (auto* v : {&c.seconds, &c.relMse, &c.rmse, &c.mape}) (*v)[k] /= c.runs[k];

  std::string md =
      "# quartet-bench report\n\nErrors are means over seeds at the last checkpoint (equal time). "
      "Speed-up over " +
      baseline + ": the time " + baseline +
      " needs to reach the method's final relMSE (log–log interpolation of its mean curve) over "
      "the "
      "method's time; \">\" when " +
      baseline +
      " never got there within its budget.\n\n"
      "The plots and the equal-time images (the last checkpoint of seed 1, whole and a zoomed "
      "crop where the methods differ most) come from a second step, `python3 tools/bench_plots.py "
      "OUT/results.csv OUT` (python3-matplotlib).\n";
  for (const std::string& scene : sceneOrder) {
    md += "\n## " + scene + "\n\n![" + scene + ": relMSE versus time](" + scene +
          "-relmse.png)\n\n![" + scene + ": the images at equal time](" + scene +
          "-equal-time.png)\n\n" + "| method | seconds | relMSE | RMSE | MAPE | speed-up over " +
          baseline + " | seconds to " + baseline + "'s final relMSE |\n|---|---|---|---|---|---|---|\n";
    const auto& methods = curves[scene];
    const auto base = methods.find(baseline);
    // The target error: the baseline's at its budget; "–" when a method never reached it.
    auto reachTarget = [&](const Curve& c) -> std::string {
      if (base == methods.end() || base->second.relMse.empty()) return "–";
      const auto t = timeToReachError(c.seconds, c.relMse, base->second.relMse.back());
      return t ? format("%.3g", *t) : std::string("–");
    };
    for (const std::string& method : methodOrder) {
      const auto it = methods.find(method);
      if (it == methods.end() || it->second.seconds.empty()) continue;
      const Curve& c = it->second;
      const double t = c.seconds.back(), e = c.relMse.back();
      std::string speedUp = "–";
      if (method == baseline) {
        speedUp = "1× (baseline)";
      } else if (base != methods.end() && !base->second.seconds.empty() && t > 0.0) {
        if (const auto reach = timeToReachError(base->second.seconds, base->second.relMse, e))
          speedUp = format("%.3g×", *reach / t);
        else
          speedUp = format(">%.3g×", base->second.seconds.back() / t);
      }
      md += "| " + method + " | " + format("%.3g", t) + " | " + format("%.4g", e) + " | " +
            format("%.4g", c.rmse.back()) + " | " + format("%.4g", c.mape.back()) + " | " +
            speedUp + " | " + reachTarget(c) + " |\n";
    }
  }
  return md;
}

}  // namespace quartet
