// Loading an export: a folder with stage.xml …, or a .tbg archive.
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "hrt/error.hpp"
#include "hrt/limits.hpp"
#include "hrt/project.hpp"

namespace hrt {

struct LoadOptions {
  LoadLimits limits;
  // The largest texture side the engine takes (0: any). Sheets wider or taller are repacked into
  // pages of at most that side, and draw data names each batch's page (Project::textureOf). A
  // compiled .hrt keeps the pages it was converted with; opening one whose textures exceed this
  // side is an error that says to convert it with the side.
  uint32_t maxTextureSide = 0;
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

// The bytes of one file of the export `project` was loaded from, whatever its container: a folder,
// a .tbg archive, or the export a .hrt file refers to (Project::origin). `relativePath` is relative
// to the export's root ("audio/hop.wav"; a sound's is project.str(project.sounds[i].path)) and may
// not leave it: absolute paths and ".." are refused. Each call opens the export anew, so a game
// reads its sounds once, at load. Errors name the file and say why (not found, no export to read
// from: a .hrt with embedded textures and no export beside it, too large for `limits`).
Result<std::string> readExportFile(const Project& project, std::string_view relativePath,
                                   const LoadLimits& limits = {});

}  // namespace hrt
