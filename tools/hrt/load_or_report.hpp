// Loads an export for a command, printing the error (file:line: message) to stderr on failure.
#pragma once

#include <cstdio>
#include <optional>

#include "hrt/load.hpp"
#include "progress.hpp"

namespace hrt::cli {

// `progress`, when given, shows the load and is cleared before anything is printed.
inline std::optional<LoadedProject> loadOrReport(const std::string& input, const LoadOptions& options = {},
                                                 Progress* progress = nullptr) {
  if (progress) progress->phase("loading " + input);
  Result<LoadedProject> loaded = loadProject(input, options);
  if (progress) progress->clear();
  if (!loaded) {
    std::fprintf(stderr, "hrt: error: %s\n", loaded.error().toString().c_str());
    return std::nullopt;
  }
  return std::move(loaded.value());
}

}  // namespace hrt::cli
