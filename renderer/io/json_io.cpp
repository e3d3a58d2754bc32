#include "io/json_io.h"

#include <cerrno>
#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>

namespace quartet {

std::string formatJson(const nlohmann::json& value) {
  return value.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

void writeJson(const std::filesystem::path& path, const nlohmann::json& value, Overwrite mode) {
  writeFileAtomically(path, formatJson(value), mode);
}

nlohmann::json readJson(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) {
    throw std::runtime_error(path.string() +
                             ": cannot open: " + std::generic_category().message(errno));
  }
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& error) {
    // nlohmann's message is "[json.exception.parse_error.101] parse error at line L, column C:
    // ..." on one line; keep it after the file name.
    throw std::runtime_error(path.string() + ": " + error.what());
  }
}

}  // namespace quartet
