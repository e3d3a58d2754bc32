#include "bench/performance_results.h"

#include <charconv>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "bench/bench_results.h"

namespace quartet {

const char* const kPerformanceCsvHeader =
    "kind,scene,method,threads,width,height,steps,count,unit,wall_seconds,cpu_seconds,"
    "peak_rss_bytes,deposits,effect,stored_triangles,instances,load_seconds";
// Before the scale rows: read, with those three 0.
constexpr const char* kPerformanceCsvHeader14 =
    "kind,scene,method,threads,width,height,steps,count,unit,wall_seconds,cpu_seconds,"
    "peak_rss_bytes,deposits,effect";
// Before the effect rows: read, with no effect.
constexpr const char* kPerformanceCsvHeader13 =
    "kind,scene,method,threads,width,height,steps,count,unit,wall_seconds,cpu_seconds,"
    "peak_rss_bytes,deposits";
// Before the gather rows: read, with deposits 0.
constexpr const char* kPerformanceCsvHeader12 =
    "kind,scene,method,threads,width,height,steps,count,unit,wall_seconds,cpu_seconds,"
    "peak_rss_bytes";

const char* performanceKindName(PerformanceKind kind) {
  switch (kind) {
    case PerformanceKind::Rays:
      return "rays";
    case PerformanceKind::Throughput:
      return "throughput";
    case PerformanceKind::Memory:
      return "memory";
    case PerformanceKind::Gather:
      return "gather";
    case PerformanceKind::EffectOn:
      return "effect_on";
    case PerformanceKind::EffectOff:
      return "effect_off";
    case PerformanceKind::LightPass:
      return "light_pass";
    case PerformanceKind::Cost:
      return "cost";
    case PerformanceKind::Scale:
      return "scale";
  }
  return "?";
}

namespace {

// %.17g: doubles read back bit for bit.
std::string number(double v) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

template <typename T>
T parseNumber(const std::string& field, const char* column, const std::string& where) {
  T value{};
  const char* end = field.data() + field.size();
  const auto [ptr, ec] = std::from_chars(field.data(), end, value);
  if (field.empty() || ec != std::errc() || ptr != end)
    throw std::runtime_error(where + ": " + column + " '" + field + "' is not a number");
  return value;
}

PerformanceKind parseKind(const std::string& field, const std::string& where) {
  for (PerformanceKind k :
       {PerformanceKind::Rays, PerformanceKind::Throughput, PerformanceKind::Memory,
        PerformanceKind::Gather, PerformanceKind::EffectOn, PerformanceKind::EffectOff,
        PerformanceKind::LightPass, PerformanceKind::Cost, PerformanceKind::Scale})
    if (field == performanceKindName(k)) return k;
  throw std::runtime_error(where + ": unknown kind '" + field + "'");
}

}  // namespace

std::string formatPerformanceCsv(const std::vector<PerformanceRow>& rows) {
  std::string csv = std::string(kPerformanceCsvHeader) + "\n";
  for (const PerformanceRow& r : rows)
    csv += std::string(performanceKindName(r.kind)) + ',' + csvEscape(r.scene) + ',' +
           csvEscape(r.method) + ',' + std::to_string(r.threads) + ',' + std::to_string(r.width) +
           ',' + std::to_string(r.height) + ',' + std::to_string(r.steps) + ',' +
           std::to_string(r.count) + ',' + csvEscape(r.unit) + ',' + number(r.wallSeconds) + ',' +
           number(r.cpuSeconds) + ',' + std::to_string(r.peakRssBytes) + ',' +
           std::to_string(r.deposits) + ',' + csvEscape(r.effect) + ',' +
           std::to_string(r.storedTriangles) + ',' + std::to_string(r.instances) + ',' +
           number(r.loadSeconds) + '\n';
  return csv;
}

std::vector<std::string> splitCsvRecord(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c != '"') {
        fields.back() += c;
      } else if (i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else {
        quoted = false;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

std::vector<PerformanceRow> parsePerformanceCsv(const std::string& text,
                                                const std::string& source) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) ||
      (line != kPerformanceCsvHeader && line != kPerformanceCsvHeader14 &&
       line != kPerformanceCsvHeader13 && line != kPerformanceCsvHeader12))
    throw std::runtime_error(source + ": line 1: not a performance.csv header");
  const size_t columns = line == kPerformanceCsvHeader     ? 17
                         : line == kPerformanceCsvHeader14 ? 14
                         : line == kPerformanceCsvHeader13 ? 13
                                                           : 12;
  std::vector<PerformanceRow> rows;
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    const std::string where = source + ": line " + std::to_string(number);
    const std::vector<std::string> f = splitCsvRecord(line);
    if (f.size() != columns)
      throw std::runtime_error(where + ": " + std::to_string(f.size()) + " fields, expected " +
                               std::to_string(columns));
    PerformanceRow r;
    r.kind = parseKind(f[0], where);
    r.scene = f[1];
    r.method = f[2];
    r.threads = parseNumber<int>(f[3], "threads", where);
    r.width = parseNumber<int>(f[4], "width", where);
    r.height = parseNumber<int>(f[5], "height", where);
    r.steps = parseNumber<uint64_t>(f[6], "steps", where);
    r.count = parseNumber<uint64_t>(f[7], "count", where);
    r.unit = f[8];
    r.wallSeconds = parseNumber<double>(f[9], "wall_seconds", where);
    r.cpuSeconds = parseNumber<double>(f[10], "cpu_seconds", where);
    r.peakRssBytes = parseNumber<uint64_t>(f[11], "peak_rss_bytes", where);
    if (columns >= 13) r.deposits = parseNumber<uint64_t>(f[12], "deposits", where);
    if (columns >= 14) r.effect = f[13];
    if (columns >= 17) {
      r.storedTriangles = parseNumber<uint64_t>(f[14], "stored_triangles", where);
      r.instances = parseNumber<uint64_t>(f[15], "instances", where);
      r.loadSeconds = parseNumber<double>(f[16], "load_seconds", where);
    }
    rows.push_back(r);
  }
  return rows;
}

}  // namespace quartet
