// Loading an export: a folder with stage.xml …, or a .tbg archive.
#pragma once

#include <memory>
#include <string>

#include "hrt/error.hpp"
#include "hrt/limits.hpp"
#include "hrt/project.hpp"

namespace hrt {

struct LoadOptions {
  LoadLimits limits;
};

struct LoadedProject {
  std::shared_ptr<const Project> project;
  Diagnostics diagnostics;   // warnings: unknown tags/attributes, missing sprites, ...
};

// Reads and compiles an export. Fails on the first error (file:line and the problem); problems
// that do not prevent evaluation are returned as warnings.
Result<LoadedProject> loadProject(const std::string& path, const LoadOptions& options = {});

// Checks an export as thoroughly as possible and returns every problem found (errors and
// warnings), including those loadProject tolerates, and decodes every image.
Diagnostics validateExport(const std::string& path, const LoadOptions& options = {});

}  // namespace hrt
