// quartet-snapshot-check FOLDER [MIN_ITERATIONS]: the end-to-end test's judge of a viewer
// snapshot. Exactly one snapshot (EXR, PNG, JSON) must be in FOLDER: the EXR decodes to a
// finite, non-black image, the PNG has the same size and is not black, the JSON holds the
// render's stats (iterations >= MIN_ITERATIONS, per-chain and per-exchange reports). Prints one
// line and exits 0 when all hold, 1 otherwise.
// quartet-snapshot-check --get FOLDER POINTER: prints the JSON value at POINTER (RFC 6901, e.g.
// /stats/iterations) of the one snapshot in FOLDER, for the test script to compare.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "io/exr_io.h"
#include "io/png_io.h"

namespace fs = std::filesystem;

int fail(const std::string& why) {
  std::printf("snapshot check FAILED: %s\n", why.c_str());
  return 1;
}

// The one snapshot JSON in folder, or "" when there is not exactly one.
fs::path onlyJson(const fs::path& folder) {
  fs::path json;
  int count = 0;
  for (const auto& e : fs::directory_iterator(folder))
    if (e.path().extension() == ".json") json = e.path(), ++count;
  return count == 1 ? json : fs::path{};
}

int printValue(const fs::path& folder, const std::string& pointer) {
  const fs::path json = onlyJson(folder);
  if (json.empty()) return fail("expected one snapshot JSON in " + folder.string());
  try {
    std::ifstream in(json);
    const nlohmann::json j = nlohmann::json::parse(in);
    std::printf("%s\n", j.at(nlohmann::json::json_pointer(pointer)).dump().c_str());
    return 0;
  } catch (const std::exception& e) {
    return fail(json.string() + ": " + e.what());
  }
}

int main(int argc, char** argv) {
  if (argc == 4 && std::string(argv[1]) == "--get") return printValue(argv[2], argv[3]);
  if (argc < 2) return fail("usage: quartet-snapshot-check FOLDER [MIN_ITERATIONS]");
  const long minIterations = argc > 2 ? std::stol(argv[2]) : 1;
  fs::path exr, png, json;
  int count = 0;
  for (const auto& e : fs::directory_iterator(argv[1])) {
    const auto ext = e.path().extension();
    if (ext == ".exr") exr = e.path(), ++count;
    if (ext == ".png") png = e.path();
    if (ext == ".json") json = e.path();
  }
  if (count != 1 || png.empty() || json.empty())
    return fail("expected one EXR+PNG+JSON snapshot in " + std::string(argv[1]));
  if (exr.stem() != png.stem() || exr.stem() != json.stem())
    return fail("snapshot files do not share a name");
  try {
    const quartet::Image image = quartet::readExr(exr);
    double sum = 0.0;
    for (float v : image.rgb) {
      if (!std::isfinite(v)) return fail("non-finite value in " + exr.string());
      sum += v;
    }
    if (!(sum > 0.0)) return fail(exr.string() + " is black");
    const quartet::DisplayImage shown = quartet::readPng(png);
    if (shown.width != image.width || shown.height != image.height)
      return fail("PNG and EXR sizes differ");
    size_t lit = 0;
    for (uint8_t b : shown.rgb) lit += b > 0;
    if (lit < shown.rgb.size() / 10) return fail(png.string() + " is (nearly) black");
    std::ifstream in(json);
    const nlohmann::json j = nlohmann::json::parse(in);
    const nlohmann::json& stats = j.at("stats");
    if (stats.at("iterations").get<long>() < minIterations)
      return fail("only " + std::to_string(stats.at("iterations").get<long>()) +
                  " iterations in the snapshot");
    if (!stats.contains("chains") || !stats.contains("exchanges"))
      return fail("stats lack chains or exchanges");
    if (j.at("viewer").at("snapshot") != "manual") return fail("not a manual snapshot");
    std::printf("snapshot check ok: %s (%dx%d, %ld iterations)\n", exr.stem().c_str(), image.width,
                image.height, stats.at("iterations").get<long>());
    return 0;
  } catch (const std::exception& e) {
    return fail(e.what());
  }
}
