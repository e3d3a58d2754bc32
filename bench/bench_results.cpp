#include "bench/bench_results.h"

#include <cstdio>

namespace quartet {

const char* const kResultsCsvHeader =
    "scene,method,seed,checkpoint,seconds,cpu_seconds,iterations,light_paths,relmse,rmse,mape,"
    "hard_relmse,hard_rmse,hard_mape,hard_pixels,relmse_eps1e-3,relmse_q1,relmse_q2,relmse_q3,"
    "relmse_q4,"
    "relmse_q5,indirect_relmse,indirect_relmse_eps1e-3";

std::string csvEscape(std::string_view field) {
  if (field.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(field);
  std::string quoted = "\"";
  for (char c : field) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + '"';
}

namespace {

// %.9g: nine significant digits round-trip the float images' errors for the plots.
std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", v);
  return buffer;
}

}  // namespace

std::string formatResultsCsv(const std::vector<BenchRow>& rows) {
  std::string csv = std::string(kResultsCsvHeader) + "\n";
  for (const BenchRow& r : rows) {
    csv += csvEscape(r.scene) + ',' + csvEscape(r.method) + ',' + std::to_string(r.seed) + ',' +
           std::to_string(r.checkpoint) + ',' + number(r.seconds) + ',' + number(r.cpuSeconds) +
           ',' + std::to_string(r.iterations) + ',' + std::to_string(r.lightPaths) + ',' +
           number(r.whole.relMse) + ',' + number(r.whole.rmse) + ',' + number(r.whole.mape) + ',';
    if (r.hard)
      csv += number(r.hard->relMse) + ',' + number(r.hard->rmse) + ',' + number(r.hard->mape) +
             ',' + std::to_string(r.hard->pixels);
    else
      csv += ",,,";
    csv += ',' + number(r.whole.relMseFine);
    for (double q : r.whole.relMseByQuintile) csv += ',' + number(q);
    csv += r.indirect ? ',' + number(r.indirect->relMse) + ',' + number(r.indirect->relMseFine)
                      : std::string(",,");
    csv += '\n';
  }
  return csv;
}

}  // namespace quartet
