#pragma once
// What every Quartet executable does with its command line: usage errors are one line on
// stderr naming the program, exit code 2; --help prints and exits 0.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <optional>
#include <string>

namespace quartet {

inline int failWith(const char* program, const std::string& message) {
  std::fprintf(stderr, "%s: %s\n", program, message.c_str());
  return 2;
}

// Parses argv; returns the exit code when the program must stop now (help, usage error).
inline std::optional<int> parseCommandLine(CLI::App& app, int argc, char** argv,
                                           const char* program) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return failWith(program, std::string(e.what()) + " (see --help)");
  }
  return std::nullopt;
}

}  // namespace quartet
