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
  // Keep the timed values' names (Curve::name), and so every copy of a curve. By default a file
  // has neither: nothing reads the names once attrlinks are bound, and channels with equal keys
  // share one curve (the demo's 415 curves are 102). Poses are the same bit for bit either way.
  bool keepCurveNames = false;
  LoadLimits limits;
};

// Writes `project` (loaded from its origin) to `outPath`. Textures are referenced by the path of
// the export relative to the output folder, or embedded. The file is written to a temporary name
// and renamed into place: a failure leaves no partial file and keeps any previous one.
HRT_API Status writeCompiledProject(const Project& project, const std::string& outPath, const ConvertOptions& options);

// Sheet pixels (loadSheetPixels) are in hrt/textures.hpp.

}  // namespace hrt
