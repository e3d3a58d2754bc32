#include "bench/memory_probe.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "bench/bench_clock.h"

extern char** environ;

namespace quartet {

namespace fs = std::filesystem;

std::vector<std::string> memoryRunArguments(const MemoryRunSettings& s) {
  const bool pt = s.settings.pathTracer();
  std::vector<std::string> a{s.renderExecutable.string(), s.scene.string(),
                             pt ? "--spp" : "--iterations", std::to_string(s.iterations)};
  for (std::string_view key : kMemoryRunSettings) {
    const SettingSpec* spec = findSetting(key);
    if (!spec) throw std::logic_error("memoryRunArguments: no setting " + std::string(key));
    if (pt && spec->scope == SettingScope::Photon) continue;
    a.emplace_back(spec->flag);
    a.push_back(settingText(*spec, s.settings));
  }
  for (const char* x : {"--out", "", "--overwrite", "--quiet"})
    a.push_back(*x ? std::string(x) : s.outPrefix.string());
  return a;
}

uint64_t peakRssFromRenderJson(const std::string& text, const std::string& source) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error&) {
    throw std::runtime_error(source + ": not JSON");
  }
  const auto memory = j.find("memory");
  if (memory == j.end() || !memory->is_object())
    throw std::runtime_error(source +
                             ": no \"memory\" object (a quartet-render without peak RSS?)");
  const auto peak = memory->find("peakRssBytes");
  if (peak == memory->end() || !peak->is_number_unsigned())
    throw std::runtime_error(source + ": memory.peakRssBytes is missing or not a byte count");
  return peak->get<uint64_t>();
}

SceneLoadFacts sceneLoadFromRenderJson(const std::string& text) {
  SceneLoadFacts f;
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return f;
  if (const auto g = j.find("geometry"); g != j.end() && g->is_object()) {
    f.storedTriangles = g->value("storedTriangles", uint64_t(0));
    f.drawnTriangles = g->value("drawnTriangles", uint64_t(0));
    f.instances = g->value("instances", uint64_t(0));
  }
  if (const auto t = j.find("timings"); t != j.end() && t->is_object())
    if (const auto phases = t->find("loadPhases"); phases != t->end() && phases->is_object())
      for (const auto& [name, seconds] : phases->items())
        if (seconds.is_number()) f.loadSeconds += seconds.get<double>();
  return f;
}

namespace {

std::string lastLine(const fs::path& file) {
  std::ifstream in(file);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

std::string readFile(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": cannot read");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

MemoryMeasurement measurePeakRss(const MemoryRunSettings& s) {
  const std::vector<std::string> args = memoryRunArguments(s);
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const std::string log = s.outPrefix.string() + ".log";
  const std::string what = s.renderExecutable.filename().string() + " --method " +
                           s.settings.method + " at " + std::to_string(s.settings.photon.width) +
                           "x" + std::to_string(s.settings.photon.height);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, log.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  const double start = wallSeconds();
  const int spawned = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0)
    throw std::runtime_error(s.renderExecutable.string() +
                             ": cannot run: " + std::strerror(spawned));
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw std::runtime_error(what + ": waitpid: " + std::strerror(errno));
  MemoryMeasurement m;
  m.wallSeconds = wallSeconds() - start;
  if (WIFSIGNALED(status))
    throw std::runtime_error(what + ": killed by signal " + std::to_string(WTERMSIG(status)));
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error(what + ": exit " + std::to_string(WEXITSTATUS(status)) + ": " +
                             lastLine(log));
  const std::string json = s.outPrefix.string() + ".json";
  const std::string text = readFile(json);
  m.peakRssBytes = peakRssFromRenderJson(text, json);
  m.scene = sceneLoadFromRenderJson(text);
  return m;
}

fs::path siblingExecutable(const std::string& name) {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("/proc/self/exe: cannot read: " + ec.message());
  const fs::path sibling = self.parent_path() / name;
  if (access(sibling.c_str(), X_OK) != 0)
    throw std::runtime_error(sibling.string() + ": " + std::strerror(errno));
  return sibling;
}

}  // namespace quartet
