#pragma once
// JSON sidecars (settings, statistics) written atomically beside the images they describe.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "io/atomic_file.h"

namespace quartet {

// formatJson: pretty-printed (2-space indent) with a trailing newline. Non-finite numbers become
// null and invalid UTF-8 in strings is replaced with U+FFFD rather than failing the write. Throws
// std::runtime_error with one line "FILE: problem".
std::string formatJson(const nlohmann::json& value);
void writeJson(const std::filesystem::path& path, const nlohmann::json& value, Overwrite mode);

// Throws std::runtime_error with one line "FILE: problem".
nlohmann::json readJson(const std::filesystem::path& path);

}  // namespace quartet
