#pragma once
// quartet-bench's performance.csv: one row per measured side (a kernel's rays, a method's paths
// at a thread count, a method's peak memory at a resolution). Rows hold the raw counts and
// seconds; rates and ratios are derived by whoever reads them (performance_report.h does).
#include <cstdint>
#include <string>
#include <vector>

namespace quartet {

// Gather: one sppm iteration's light pass at one image size (its cost per path must
// follow the deposits per path, not the image size); count = light paths, deposits = their
// deposits, wallSeconds = the light pass.
// LightPass: a photon method's light passes alone over the throughput rows' timed iterations
// (what a chain path costs against a uniform one), two rows per side: unit
// "light_paths" (count = paths, deposits = their deposits) and unit "rays" (count = their
// closest-hit rays), both with wallSeconds = the light passes' time.
// Cost: the throughput rows' iterations' CPU-time samples of one component (metrics/
// cost_profile.h), unit = its name (costComponentName), count = samples: phases outside the
// light pass, and within it where the threads were. Shares of the throughput row's CPU seconds.
// EffectOn / EffectOff: one method's paths on a scene that uses `effect` and on the same scene
// with that effect stripped (what each effect costs the scenes that call for it).
// Scale: one quartet-render process's first sppm iteration on a large scene: count = drawn
// triangles (unit "drawn_triangles"), storedTriangles and instances beside it, loadSeconds its
// load phases, wallSeconds and peakRssBytes the whole process.
enum class PerformanceKind {
  Rays,
  Throughput,
  Memory,
  Gather,
  EffectOn,
  EffectOff,
  LightPass,
  Cost,
  Scale
};

struct PerformanceRow {
  PerformanceKind kind = PerformanceKind::Throughput;
  std::string scene;
  std::string method;  // rays: "embree-raw", "pt" or "pt-generic"; otherwise a bench method
  int threads = 1;
  int width = 0, height = 0;
  uint64_t steps = 0;  // passes or iterations
  uint64_t count = 0;  // units counted in those steps (memory rows: 0)
  std::string unit;    // "rays", "light_paths", "camera_paths"; empty for memory rows
  double wallSeconds = 0.0;
  double cpuSeconds = 0.0;    // memory rows: 0 (the child's CPU time is not taken)
  uint64_t peakRssBytes = 0;  // memory rows only
  uint64_t deposits = 0;      // gather rows only
  std::string effect;         // effect rows only: Effects' name ("alpha-mask", ...)
  uint64_t storedTriangles = 0, instances = 0;  // scale rows only
  double loadSeconds = 0.0;                     // scale rows only
};

const char* performanceKindName(PerformanceKind kind);

extern const char* const kPerformanceCsvHeader;

// The header line, then one line per row (fields escaped as in results.csv).
std::string formatPerformanceCsv(const std::vector<PerformanceRow>& rows);

// Reads what formatPerformanceCsv wrote. Throws std::runtime_error with one line starting with
// `source` and naming the line number when the header or a row is malformed.
std::vector<PerformanceRow> parsePerformanceCsv(const std::string& text, const std::string& source);

// One CSV record split into fields (RFC 4180 quoting; no line breaks inside fields).
std::vector<std::string> splitCsvRecord(const std::string& line);

}  // namespace quartet
