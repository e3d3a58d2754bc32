#pragma once
// Errors that stop a scene from loading. what() is one line: "FILE: problem".
#include <stdexcept>
#include <string>

namespace quartet {

class SceneError : public std::runtime_error {
 public:
  SceneError(const std::string& file, const std::string& problem)
      : std::runtime_error(file + ": " + problem) {}
};

}  // namespace quartet
