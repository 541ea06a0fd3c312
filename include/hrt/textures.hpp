// The pixels of a sheet (or of one of its texture pages): what an engine uploads as a texture.
// Draw data names each batch's texture as a sheet index (RenderBatch::sheet, Project::textureOf).
#pragma once

#include <cstdint>
#include <vector>

#include "hrt/error.hpp"
#include "hrt/export.hpp"
#include "hrt/limits.hpp"
#include "hrt/project.hpp"

namespace hrt {

// The image of a sheet: its PNG decoded, or a packed sheet assembled from its loose sprites.
// Premultiplied RGBA8.
struct SheetPixels {
  int32_t width = 0, height = 0;
  std::vector<uint8_t> rgba;
};
// Reads the image from the project's embedded bytes or its export (Project::origin); part of the
// importer (libhrt_import), which reads exports. Errors name the file and say why (missing,
// undecodable, larger than `limits`, a sheet index past the last, out of memory).
HRT_API Result<SheetPixels> loadSheetPixels(const Project& project, Index sheet, const LoadLimits& limits = {});

}  // namespace hrt
