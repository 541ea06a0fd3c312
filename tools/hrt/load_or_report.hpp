// Loads an export for a command, printing the error (file:line: message) to stderr on failure.
#pragma once

#include <cstdio>
#include <optional>

#include "hrt/load.hpp"

namespace hrt::cli {

inline std::optional<LoadedProject> loadOrReport(const std::string& input, const LoadOptions& options = {}) {
  Result<LoadedProject> loaded = loadProject(input, options);
  if (!loaded) {
    std::fprintf(stderr, "hrt: error: %s\n", loaded.error().toString().c_str());
    return std::nullopt;
  }
  return std::move(loaded.value());
}

}  // namespace hrt::cli
