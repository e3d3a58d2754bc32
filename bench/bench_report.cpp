#include "bench/bench_report.h"

#include <algorithm>
#include <array>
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

// Per scene and method, each checkpoint's values over the seeds; curves are their medians.
struct Samples {
  std::vector<double> seconds, relMse, relMseFine, rmse, mape, indirect;
  std::array<std::vector<double>, 5> quintile;
};

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct Curve {
  std::vector<Samples> at;  // by checkpoint
  std::vector<double> medianOf(std::vector<double> Samples::*field) const {
    std::vector<double> out;
    for (const Samples& s : at) out.push_back(median(s.*field));
    return out;
  }
};

std::string format(const char* pattern, double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, pattern, v);
  return buffer;
}

// "median [min–max]" over the seeds.
std::string spread(const std::vector<double>& v) {
  if (v.empty()) return "–";
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  if (v.size() == 1) return format("%.4g", v[0]);
  return format("%.4g", median(v)) + " [" + format("%.3g", *lo) + "–" + format("%.3g", *hi) + "]";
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
    if (c.at.size() <= k) c.at.resize(k + 1);
    Samples& s = c.at[k];
    s.seconds.push_back(r.seconds);
    s.relMse.push_back(r.whole.relMse);
    s.relMseFine.push_back(r.whole.relMseFine);
    s.rmse.push_back(r.whole.rmse);
    s.mape.push_back(r.whole.mape);
    for (std::size_t q = 0; q < 5; ++q) s.quintile[q].push_back(r.whole.relMseByQuintile[q]);
    if (r.indirect) s.indirect.push_back(r.indirect->relMse);
  }

  std::string md =
      "# quartet-bench report\n\nThe methods of a scene and seed run interleaved, one iteration at "
      "a "
      "time, the least-charged method next; each is charged the wall time of its own steps. Errors "
      "are the median over seeds at the last checkpoint (equal time), with the range over seeds in "
      "brackets; relMSE with ε = 1e-2 and 1e-3 (Σ (x−r)²/(r²+ε)), and relMSE (ε = 1e-2) over the "
      "fifths of the pixels by reference luminance, darkest first (q1…q5); the indirect relMSE is "
      "the "
      "photon term alone against the reference minus its direct light (NAME.direct.exr), where the "
      "references have one. Speed-up over " +
      baseline + ": the time " + baseline +
      " needs to reach the method's final relMSE (log–log interpolation of its median curve) over "
      "the method's time; \">\" when " +
      baseline +
      " never got there within its budget.\n\n"
      "The plots and the equal-time images (the last checkpoint of seed 1, whole and a zoomed "
      "crop where the methods differ most) come from a second step, `python3 tools/bench_plots.py "
      "OUT/results.csv OUT` (python3-matplotlib).\n";
  for (const std::string& scene : sceneOrder) {
    md += "\n## " + scene + "\n\n![" + scene + ": relMSE versus time](" + scene +
          "-relmse.png)\n\n![" + scene + ": the images at equal time](" + scene +
          "-equal-time.png)\n\n" +
          "| method | seconds | relMSE | relMSE ε=1e-3 | MAPE | q1 | q2 | q3 | q4 | q5 | speed-up "
          "over " +
          baseline + " | seconds to " + baseline +
          "'s final relMSE | indirect relMSE "
          "|\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    const auto& methods = curves[scene];
    const auto base = methods.find(baseline);
    std::vector<double> baseSeconds, baseRel;
    if (base != methods.end()) {
      baseSeconds = base->second.medianOf(&Samples::seconds);
      baseRel = base->second.medianOf(&Samples::relMse);
    }
    for (const std::string& method : methodOrder) {
      const auto it = methods.find(method);
      if (it == methods.end() || it->second.at.empty()) continue;
      const Curve& c = it->second;
      const std::vector<double> seconds = c.medianOf(&Samples::seconds),
                                rel = c.medianOf(&Samples::relMse);
      const double t = seconds.back(), e = rel.back();
      std::string speedUp = "–";
      if (method == baseline) {
        speedUp = "1× (baseline)";
      } else if (!baseSeconds.empty() && t > 0.0) {
        if (const auto reach = timeToReachError(baseSeconds, baseRel, e))
          speedUp = format("%.3g×", *reach / t);
        else
          speedUp = format(">%.3g×", baseSeconds.back() / t);
      }
      std::string reach = "–";
      if (!baseRel.empty())
        if (const auto r = timeToReachError(seconds, rel, baseRel.back()))
          reach = format("%.3g", *r);
      const Samples& last = c.at.back();
      md += "| " + method + " | " + format("%.3g", t) + " | " + spread(last.relMse) + " | " +
            spread(last.relMseFine) + " | " + format("%.4g", median(last.mape)) + " | ";
      for (const auto& q : last.quintile) md += format("%.3g", median(q)) + " | ";
      md += speedUp + " | " + reach + " | " + spread(last.indirect) + " |\n";
    }
  }
  return md;
}

}  // namespace quartet
