#pragma once
#include <filesystem>
#include <string>

#include "session/render_session.h"

namespace quartet::test {

// A tiny, fast render of the Cornell box: 24×24, M = 2000 light paths per iteration, one thread.
inline SessionSettings tinySettings(const std::string& method = "fourchain") {
  SessionSettings s;
  s.scenePath = std::string(QUARTET_ASSETS_DIR) + "/scenes/cornell-box.gltf";
  s.method = method;
  s.photon.width = 24;
  s.photon.height = 24;
  s.photon.threads = 1;
  s.photon.photonsPerIteration = 2000;
  s.photon.seedCandidates = 2000;
  return s;
}

inline std::filesystem::path freshTempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("quartet-session-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace quartet::test
