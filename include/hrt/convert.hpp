// Compiling an export into one .hrt file (`hrt convert`).
#pragma once

#include <string>

#include "hrt/export.hpp"
#include "hrt/error.hpp"
#include "hrt/limits.hpp"
#include "hrt/project.hpp"

namespace hrt {

struct ConvertOptions {
  bool embedTextures = false;   // store sheet PNGs (packed loose sprites assembled) in the file
  LoadLimits limits;
};

// Writes `project` (loaded from its origin) to `outPath`. Textures are referenced by the path of
// the export relative to the output folder, or embedded. The file is written to a temporary name
// and renamed into place: a failure leaves no partial file and keeps any previous one.
HRT_API Status writeCompiledProject(const Project& project, const std::string& outPath, const ConvertOptions& options);

// Sheet pixels (loadSheetPixels) are in hrt/textures.hpp.

}  // namespace hrt
