// Compiling an export into one .hrt file (`hrt convert`).
#pragma once

#include <string>
#include <vector>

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

// The image of a sheet: its PNG decoded, or a packed sheet assembled from its loose sprites.
// Premultiplied RGBA8.
struct SheetPixels {
  int32_t width = 0, height = 0;
  std::vector<uint8_t> rgba;
};
HRT_API Result<SheetPixels> loadSheetPixels(const Project& project, Index sheet, const LoadLimits& limits = {});

}  // namespace hrt
